// A triangle crossing the camera plane is drawn as its visible part, not as an inverted giant.
// Uses the reference A1 projection and the reference A2 rasterize_triangle (a2_tasks_reference).
#include <catch2/catch.hpp>

#include "a1.h"
#include "rasterizer.h"
#include "support/geometry.h"
#include "support/screen_space.h"

namespace {

constexpr int W = 64, H = 64;
constexpr double fov = 45, z_near = 0.1;

// A strip of floor at y = -0.5: A and B 3 units in front of the camera, C 1 unit *behind* it.
const Eigen::Vector3d A(-0.6, -0.5, -3), B(0.6, -0.5, -3), C(0, -0.5, 1);

Eigen::Vector3d at_near_plane(const Eigen::Vector3d& in, const Eigen::Vector3d& out) {
  const double t = (-z_near - in.z()) / (out.z() - in.z());
  return in + t * (out - in);
}

}  // namespace

TEST_CASE("a triangle with one vertex behind the camera is drawn as its visible part", "[clip][pipeline]") {
  rst::rasterizer r(W, H);
  r.set_model(Eigen::Matrix4f::Identity());
  r.set_view(Eigen::Matrix4f::Identity());  // camera at the origin looking down -z
  r.set_projection(get_projection_matrix(fov, 1, z_near, 50));
  const Eigen::Vector3f white(255, 255, 255);
  const auto pos = r.load_positions({A.cast<float>(), B.cast<float>(), C.cast<float>()});
  const auto ind = r.load_indices({{0, 1, 2}});
  const auto col = r.load_colors({white, white, white});
  r.draw(pos, ind, col, rst::Primitive::Triangle);

  // Expected: the part with z_view <= -zNear, i.e. the quadrilateral A, B, B-C at the near plane,
  // C-A at the near plane, projected. In the image it is a trapezoid below the line A-B (screen
  // y ~ 19) that widens downwards and leaves through the bottom of the image.
  std::vector<Eigen::Vector2d> visible;
  for (const Eigen::Vector3d& p : {A, B, at_near_plane(B, C), at_near_plane(A, C)})
    visible.push_back(kit_test::project_to_screen(p, fov, 1, W, H));
  // The course skeleton's mistake, for the failure message: dividing C by its positive w flips it
  // to above the image, giving the triangle A, B, C' that covers the image centre.
  const Eigen::Vector2d c_flipped = kit_test::project_to_screen(C, fov, 1, W, H);
  const std::vector<Eigen::Vector2d> inverted{visible[0], visible[1], c_flipped};

  int wrong = 0, lit_in_inverted = 0, checked = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const Eigen::Vector2d centre(x + 0.5, y + 0.5);
      const double m = kit_test::signed_margin(visible, centre);
      const bool lit = !kit_test::pixel(r, x, y).isZero();
      if (lit && kit_test::signed_margin(inverted, centre) > 1e-3) ++lit_in_inverted;
      if (std::abs(m) <= 1e-3) continue;  // on an edge: either answer is right
      ++checked;
      if (lit != (m > 0)) ++wrong;
    }
  const std::string expected = kit_test::ascii(W, H, [&](int x, int y) {
    return kit_test::signed_margin(visible, {x + 0.5, y + 0.5}) > 0 ? '#' : '.';
  });
  INFO("expected (top row first):\n" << expected << "got:\n" << kit_test::ascii(r));
  INFO(lit_in_inverted << " lit pixels inside the region an unclipped (inverted) triangle would cover");
  CHECK(checked > W * H / 2);
  CHECK(wrong == 0);
  CHECK(lit_in_inverted == 0);
  // The same, pixel by pixel: the centre and the top are black, the bottom middle is covered.
  CHECK(kit_test::pixel(r, W / 2, H / 2).isZero());
  CHECK(kit_test::pixel(r, W / 2, H - 4).isZero());
  CHECK(kit_test::pixel(r, W / 2, 2) == white);
  CHECK(kit_test::pixel(r, 2, 2).isZero());  // outside the trapezoid's left edge
}

TEST_CASE("a triangle wholly behind the camera draws nothing", "[clip][pipeline]") {
  rst::rasterizer r(W, H);
  r.set_projection(get_projection_matrix(fov, 1, z_near, 50));
  const Eigen::Vector3f white(255, 255, 255);
  // In front, (x, y, -2) would cover the centre; mirrored behind the camera it must not appear.
  const auto pos = r.load_positions({{-1, -1, 2}, {1, -1, 2}, {0, 1, 2}});
  const auto ind = r.load_indices({{0, 1, 2}});
  const auto col = r.load_colors({white, white, white});
  r.draw(pos, ind, col, rst::Primitive::Triangle);
  INFO(kit_test::ascii(r));
  for (const auto& c : r.frame_buffer()) REQUIRE(c.isZero());
}
