// rst::clip_polygon: near-plane clipping in homogeneous coordinates (framework/course/clip.h).
//
// Vertices are made from view-space points with the lecture's projection for zNear = 1, zFar = 9
// (n = -1, f = -9), written out here so the test does not depend on A1:
//   w = z_view,  z_clip = (2 / (n - f)) * ((n + f) / 2 * z_view - n * f) = -1.25 * z_view - 2.25.
// So near_distance = z - w = -2.25 * (z_view + 1) (zero at z_view = -1, the near plane). The far
// plane (z_view = -9) is not clipped: beyond it, NDC z < -1 and depth > 1. x and y are passed
// through (clip x = view x): the plane does not look at them.
#include <catch2/catch.hpp>
#include <cmath>

#include "clip.h"

namespace {

rst::clip_vertex at_view(float x, float y, float z, Eigen::Vector3f color = Eigen::Vector3f::Zero()) {
  rst::clip_vertex v;
  v.position = Eigen::Vector4f(x, y, -1.25f * z - 2.25f, z);
  v.color = color;
  v.view_pos = Eigen::Vector3f(x, y, z);
  v.tex_coords = Eigen::Vector2f(x, z);
  return v;
}

const Eigen::Vector3f red(255, 0, 0), green(0, 255, 0), blue(0, 0, 255);
constexpr float tol = 1e-4f;

// The polygon after the divide (x / w, y / w) must be convex: every turn has the same sign. The
// divide is a projective map, which keeps convexity while every w has the same sign.
bool convex_after_divide(const std::vector<rst::clip_vertex>& p) {
  const size_t n = p.size();
  int positive = 0, negative = 0;
  for (size_t i = 0; i < n; ++i) {
    auto ndc = [&](size_t k) -> Eigen::Vector2f {
      const Eigen::Vector4f& c = p[k % n].position;
      return {c.x() / c.w(), c.y() / c.w()};
    };
    const Eigen::Vector2f e0 = ndc(i + 1) - ndc(i), e1 = ndc(i + 2) - ndc(i + 1);
    const float turn = e0.x() * e1.y() - e0.y() * e1.x();
    if (turn > 1e-6f) ++positive;
    if (turn < -1e-6f) ++negative;
  }
  return positive == 0 || negative == 0;
}

// Every vertex on the visible side of the near plane; returns how many lie on it.
int check_inside_and_count_on_near(const std::vector<rst::clip_vertex>& p) {
  int on = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    INFO("vertex " << i << " clip position (" << p[i].position.transpose() << ")");
    CHECK(rst::near_distance(p[i].position) >= -tol);
    if (std::abs(rst::near_distance(p[i].position)) <= tol) ++on;
  }
  return on;
}

const rst::clip_vertex* find_view_pos(const std::vector<rst::clip_vertex>& p, const Eigen::Vector3f& view) {
  for (const auto& v : p)
    if ((v.view_pos - view).norm() <= tol) return &v;
  return nullptr;
}

}  // namespace

TEST_CASE("clip_polygon keeps a triangle wholly between the planes unchanged", "[clip]") {
  // z_view = -2, -3, -8 are all between the near plane (-1) and the far plane (-9).
  const std::vector<rst::clip_vertex> in{at_view(-1, -1, -2, red), at_view(1, -1, -3, green), at_view(0, 1, -8, blue)};
  const auto out = rst::clip_polygon(in);
  REQUIRE(out.size() == 3);
  for (size_t i = 0; i < 3; ++i) {
    INFO("vertex " << i << ": expected the input vertex itself, in the same order");
    CHECK(out[i].position == in[i].position);
    CHECK(out[i].color == in[i].color);
  }
}

TEST_CASE("clip_polygon removes a triangle wholly behind the camera or wholly nearer than the near plane", "[clip]") {
  SECTION("behind the camera (z_view > 0, so w > 0): nothing of it is visible") {
    const auto out = rst::clip_polygon({at_view(-1, -1, 1), at_view(1, -1, 2), at_view(0, 1, 3)});
    INFO("got " << out.size()
                << " vertices; a triangle behind the camera must give an empty polygon "
                   "(drawing it after the divide gives the 'inverted triangle' of the course skeleton)");
    CHECK(out.empty());
  }
  SECTION("between the camera and the near plane (z_view = -0.5, near plane at -1)") {
    CHECK(rst::clip_polygon({at_view(-1, -1, -0.5f), at_view(1, -1, -0.5f), at_view(0, 1, -0.5f)}).empty());
  }
  SECTION("beyond the far plane (z_view = -20, far plane at -9) is kept: only the near plane clips") {
    CHECK(rst::clip_polygon({at_view(-1, -1, -20), at_view(1, -1, -20), at_view(0, 1, -20)}).size() == 3);
  }
}

TEST_CASE("clip_polygon with one vertex behind the camera gives the visible quadrilateral", "[clip]") {
  // A and B at z_view = -3, C behind the camera at z_view = +1. The near plane z_view = -1 cuts
  // B-C and C-A half-way (z goes -3 -> 1, it is -1 at t = 1/2), so the visible part is the
  // quadrilateral A, B, (B+C)/2, (A+C)/2 with the attributes at t = 1/2.
  const auto out = rst::clip_polygon({at_view(-1, -1, -3, red), at_view(1, -1, -3, green), at_view(0, 1, 1, blue)});
  REQUIRE(out.size() == 4);
  CHECK(check_inside_and_count_on_near(out) == 2);
  CHECK(convex_after_divide(out));

  const rst::clip_vertex* bc = find_view_pos(out, {0.5f, 0, -1});
  const rst::clip_vertex* ca = find_view_pos(out, {-0.5f, 0, -1});
  REQUIRE(bc != nullptr);
  REQUIRE(ca != nullptr);
  INFO("intersection vertices must lie on the near plane: w = z_view = -1 and near_distance = 0");
  CHECK(bc->position.w() == Approx(-1).margin(tol));
  CHECK(rst::near_distance(bc->position) == Approx(0).margin(tol));
  CHECK(rst::near_distance(ca->position) == Approx(0).margin(tol));
  INFO("colours are interpolated linearly along the edge with the same t = 1/2");
  CHECK((bc->color - Eigen::Vector3f(0, 127.5f, 127.5f)).norm() <= tol);
  CHECK((ca->color - Eigen::Vector3f(127.5f, 0, 127.5f)).norm() <= tol);
  CHECK((bc->tex_coords - Eigen::Vector2f(0.5f, -1)).norm() <= tol);
}

TEST_CASE("clip_polygon with two vertices behind the camera gives the visible triangle", "[clip]") {
  // A at z_view = -3 in front; B and C behind at +1. Both edges from A cross the near plane at
  // t = 1/2: the visible part is the triangle A, (A+B)/2, (A+C)/2.
  const auto out = rst::clip_polygon({at_view(0, 1, -3, red), at_view(-1, -1, 1, green), at_view(1, -1, 1, blue)});
  REQUIRE(out.size() == 3);
  CHECK(check_inside_and_count_on_near(out) == 2);
  CHECK(convex_after_divide(out));
  const rst::clip_vertex* ab = find_view_pos(out, {-0.5f, 0, -1});
  const rst::clip_vertex* ac = find_view_pos(out, {0.5f, 0, -1});
  REQUIRE(ab != nullptr);
  REQUIRE(ac != nullptr);
  CHECK((ab->color - Eigen::Vector3f(127.5f, 127.5f, 0)).norm() <= tol);
  CHECK((ac->color - Eigen::Vector3f(127.5f, 0, 127.5f)).norm() <= tol);
}

TEST_CASE("clip_polygon with a vertex behind the camera and one beyond the far plane gives a quadrilateral", "[clip]") {
  // A in between (z = -5), B behind the camera (+1), C beyond the far plane (-20): the near plane
  // cuts A-B and B-C; the far plane cuts nothing (it is not clipped), so four vertices remain.
  const auto out = rst::clip_polygon({at_view(0, 1, -5), at_view(-1, 0, 1), at_view(1, -1, -20)});
  REQUIRE(out.size() == 4);
  CHECK(check_inside_and_count_on_near(out) == 2);
  CHECK(convex_after_divide(out));
}

TEST_CASE("near_distance follows the lecture's matrix", "[clip]") {
  // In front of the near plane is z - w >= 0; behind the camera (w > 0) is always outside.
  CHECK(rst::near_distance(at_view(0, 0, -2).position) > 0);
  CHECK(rst::near_distance(at_view(0, 0, -1).position) == Approx(0).margin(tol));
  CHECK(rst::near_distance(at_view(0, 0, 2).position) < 0);
}
