// The course's A2 scene drawn with the reference A1 and A2 tasks: coverage, depth order and
// orientation, against an independent pinhole projection of the scene's vertices.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "a1.h"
#include "a2.h"
#include "camera.h"
#include "rasterizer.h"
#include "scene.h"
#include "support/geometry.h"
#include "support/screen_space.h"

namespace {

using namespace a2_scene;
const Eigen::Vector3f green(217, 238, 185), blue(185, 217, 238);

// The scene as the A2 app draws it at angle 0.
rst::rasterizer& drawn_scene() {
  static rst::rasterizer r = [] {
    rst::rasterizer r(width, height);
    r.set_model(get_model_matrix(0));
    r.set_view(get_view_matrix(eye_pos));
    r.set_projection(get_projection_matrix(45, 1, 0.1f, 50));
    r.draw(r.load_positions(positions), r.load_indices(indices), r.load_colors(colors), rst::Primitive::Triangle);
    return r;
  }();
  return r;
}

std::vector<Eigen::Vector2d> screen_triangle(int first) {
  std::vector<Eigen::Vector2d> t;
  for (int k = 0; k < 3; ++k)
    t.push_back(kit_test::project_to_screen((positions[first + k] - eye_pos).cast<double>(), 45, 1, width, height));
  return t;
}

// The lecture's depth for a view-space z, n = -0.1, f = -50: (1 - z_ndc) / 2.
double expected_depth(double z_view) {
  const double n = -0.1, f = -50;
  const double z_ndc = (n + f) / (n - f) - 2 * n * f / ((n - f) * z_view);
  return (1 - z_ndc) / 2;
}

std::string describe(const Eigen::Vector3f& c) {
  if (c == green) return "green";
  if (c == blue) return "blue";
  if (c.isZero()) return "black";
  return kit_test::str(c);
}

}  // namespace

TEST_CASE("A2 reference: the course scene's coverage and depth order, pixel by pixel", "[a2][reference]") {
  const rst::rasterizer& r = drawn_scene();
  const auto g = screen_triangle(0), b = screen_triangle(3);
  int checked = 0, wrong = 0;
  std::string first_wrong;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Eigen::Vector2d c(x + 0.5, y + 0.5);
      const double mg = kit_test::signed_margin(g, c), mb = kit_test::signed_margin(b, c);
      if (std::abs(mg) <= 1e-2 || std::abs(mb) <= 1e-2) continue;  // near an edge: ambiguous
      ++checked;
      // Green (view z = -7) is nearer than blue (view z = -10), so it wins where they overlap.
      const Eigen::Vector3f expected = mg > 0 ? green : mb > 0 ? blue : Eigen::Vector3f::Zero();
      const Eigen::Vector3f got = kit_test::pixel(r, x, y);
      if (got != expected && wrong++ == 0)
        first_wrong = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + "): expected " + describe(expected) +
                      ", got " + describe(got);
    }
  INFO(wrong << " of " << checked << " unambiguous pixels differ; first: " << first_wrong);
  CHECK(checked > width * height * 9 / 10);
  CHECK(wrong == 0);
}

TEST_CASE("A2 reference: the nearer green triangle wins where the two overlap", "[a2][reference]") {
  const rst::rasterizer& r = drawn_scene();
  const auto g = screen_triangle(0), b = screen_triangle(3);
  // (1, 0.5, -2) on the green triangle projects to about (470.7, 410.3); that pixel is inside
  // the blue triangle too (at least 10 px from every edge of both).
  const int x = 470, y = 410;
  REQUIRE(kit_test::signed_margin(g, {x + 0.5, y + 0.5}) > 10);
  REQUIRE(kit_test::signed_margin(b, {x + 0.5, y + 0.5}) > 10);
  INFO("pixel (" << x << ", " << y << ") is " << describe(kit_test::pixel(r, x, y))
                 << "; blue here means the depth test keeps the farther triangle (inverted depth, e.g. the "
                    "course skeleton's viewport z mapping with the lecture's matrix)");
  CHECK(kit_test::pixel(r, x, y) == green);
  CHECK(r.depth_buffer()[r.get_index(x, y)] == Approx(expected_depth(-7)).epsilon(1e-5));
  INFO("depth is smaller for the nearer triangle: green " << expected_depth(-7) << ", blue " << expected_depth(-10));
  CHECK(expected_depth(-7) < expected_depth(-10));
}

TEST_CASE("A2 reference: pixels inside only the blue triangle are blue", "[a2][reference]") {
  const rst::rasterizer& r = drawn_scene();
  const auto g = screen_triangle(0), b = screen_triangle(3);
  const int x = 600, y = 300;  // below the green triangle's base (screen y = 350), inside blue
  REQUIRE(kit_test::signed_margin(g, {x + 0.5, y + 0.5}) < -10);
  REQUIRE(kit_test::signed_margin(b, {x + 0.5, y + 0.5}) > 10);
  CHECK(describe(kit_test::pixel(r, x, y)) == "blue");
  CHECK(r.depth_buffer()[r.get_index(x, y)] == Approx(expected_depth(-10)).epsilon(1e-5));
  CHECK(r.depth_buffer()[r.get_index(5, 5)] == std::numeric_limits<float>::infinity());  // background
}

TEST_CASE("A2 reference: the image is the right way up", "[a2][reference]") {
  // The green apex (0, 2, -2) is 7 units in front of the camera and 2 up: screen y = 350 (1 + 2
  // cot(22.5 deg) / 7) = 591.4, so near the top of the image (buffer row 700 - 1 - 591 = 108).
  const rst::rasterizer& r = drawn_scene();
  CHECK(describe(kit_test::pixel(r, 350, 585)) == "green");
  INFO("a green pixel at the mirrored place (350, 114) means the image is upside down");
  CHECK(describe(kit_test::pixel(r, 350, height - 1 - 585)) == "black");
  // The topmost non-black row of the buffer (row 0 = top) is the apex's row.
  int top_row = -1;
  for (int row = 0; row < height && top_row < 0; ++row)
    for (int x = 0; x < width; ++x)
      if (!r.frame_buffer()[row * width + x].isZero()) {
        top_row = row;
        break;
      }
  INFO("the first non-black buffer row is " << top_row);
  CHECK(top_row >= 107);
  CHECK(top_row <= 110);
}
