// Depth: the float depth buffer with depth = (1 - z_ndc) / 2 (framework/course/viewport.h) and the
// strict less-than test (docs/students/conventions.md: a fragment passes when its depth is less than the
// stored one, so ties keep the earlier fragment). Two surfaces a distance delta apart keep their
// order while delta is above the smallest separable distance, about 2^-24 d^2 / zNear at distance
// d from the eye (d well before zFar); below it they get the same depth and the one drawn first
// stays. The depth_precision command prints the table (docs/instructors/robustness.md).
#include <catch2/catch.hpp>

#include "depth_precision.h"

using kit_robustness::camera;

namespace {

const Eigen::Vector3f red(255, 0, 0), green(0, 255, 0);

struct pair_result {
  int near_shown = 0, far_shown = 0;
};

// Draws the wall at `near_d` in red and the one at `far_d` in green, in the given order, and
// counts which colour each pixel shows.
pair_result draw_walls(const camera& cam, float near_d, float far_d, bool near_first) {
  rst::rasterizer r(cam.width, cam.height);
  auto draw = [&](float d, const Eigen::Vector3f& c) {
    kit_robustness::draw_view_space(r, cam, kit_robustness::wall(d), {{0, 1, 2}, {0, 2, 3}}, {c, c, c, c});
  };
  if (near_first) {
    draw(near_d, red);
    draw(far_d, green);
  } else {
    draw(far_d, green);
    draw(near_d, red);
  }
  pair_result result;
  for (const auto& c : r.frame_buffer()) {
    result.near_shown += c == red;
    result.far_shown += c == green;
  }
  return result;
}

struct depth_case {
  double z_near, z_far, distance, separation;
};

}  // namespace

TEST_CASE("depth: surfaces a stated distance apart keep their order in either drawing order, near 1e-3 to far 1e5",
          "[depth]") {
  // Each separation is at least 4 times the smallest separable distance the depth_precision
  // command measures there (about 2^-24 d^2 / zNear).
  const depth_case cases[] = {
      {0.1, 50, 1, 1e-5},   {0.1, 50, 10, 1e-3},    {0.1, 50, 45, 0.02}, {1e-3, 1e5, 0.01, 1e-7}, {1e-3, 1e5, 1, 1e-3},
      {1e-3, 1e5, 100, 10}, {1e-3, 1e5, 1000, 500}, {1, 1e5, 1e4, 100},  {10, 1e5, 1e5, 2000},    {1e-3, 1, 0.5, 1e-4},
  };
  for (const depth_case& c : cases) {
    const camera cam{45, 1, c.z_near, c.z_far, 8, 8};
    const float near_d = float(c.distance), far_d = float(c.distance + c.separation);
    INFO("zNear " << c.z_near << ", zFar " << c.z_far << ": walls at " << near_d << " and " << far_d);
    const pair_result near_first = draw_walls(cam, near_d, far_d, true);
    const pair_result far_first = draw_walls(cam, near_d, far_d, false);
    CHECK(near_first.near_shown == 64);
    CHECK(far_first.near_shown == 64);
  }
}

TEST_CASE("depth: below the smallest separable distance the order is lost and the first drawn stays", "[depth]") {
  // Stated limits (each separation at most a tenth of the measured smallest separable distance):
  // the two walls get the same depth on most pixels, so the farther one, drawn first, stays there.
  const depth_case cases[] = {
      {0.1, 50, 45, 1e-4},     // the course's planes, near the far plane
      {1e-3, 1e5, 100, 0.01},  // zNear = 1e-3: 1 cm at 100 m is not resolved
      {1e-3, 1e5, 1000, 1},    //               nor 1 m at 1 km
      {1e-3, 1e5, 1e5, 5e4},   // beyond the far plane every depth rounds to 1
  };
  for (const depth_case& c : cases) {
    const camera cam{45, 1, c.z_near, c.z_far, 8, 8};
    const float near_d = float(c.distance), far_d = float(c.distance + c.separation);
    INFO("zNear " << c.z_near << ", zFar " << c.z_far << ": walls at " << near_d << " and " << far_d);
    const pair_result far_first = draw_walls(cam, near_d, far_d, false);
    INFO(far_first.far_shown << " of 64 pixels keep the farther wall");
    CHECK(far_first.far_shown > 32);
    const std::vector<float> nearer = kit_robustness::wall_depths(cam, near_d);
    const std::vector<float> farther = kit_robustness::wall_depths(cam, far_d);
    int equal = 0;
    for (size_t i = 0; i < nearer.size(); ++i) equal += nearer[i] == farther[i];
    INFO(equal << " of 64 pixels give both walls the same depth");
    CHECK(equal > 32);
  }
}

TEST_CASE("depth: the depth_precision figures hold for rendered walls", "[depth]") {
  // The command's figure, checked with the depth test itself (colours, both drawing orders) at
  // twice the figure, and compared with the first-order estimate (one float step of the depth
  // over the slope of depth(d)): from 1 to 4 times it (measured: 2.2 to 3.6; the matrix product and
  // the divide add rounding of their own).
  const std::pair<double, double> planes[] = {{0.1, 50}, {1e-3, 1e5}, {1, 1e5}};
  double worst_ratio = 0, best_ratio = std::numeric_limits<double>::infinity();
  for (const auto& [z_near, z_far] : planes) {
    const camera cam{45, 1, z_near, z_far, 8, 8};
    // Up to zFar / 100: farther, the separable distance is no longer small against the distance
    // and the first-order estimate does not apply.
    for (double d = 2 * z_near; d < 0.01 * z_far; d *= 7) {
      const double separable = kit_robustness::smallest_separable_distance(cam, d);
      const double estimate = kit_robustness::depth_step_estimate(z_near, z_far, d);
      INFO("zNear " << z_near << ", zFar " << z_far << ", distance " << d << ": smallest separable " << separable
                    << ", estimate " << estimate);
      worst_ratio = std::max(worst_ratio, separable / estimate);
      best_ratio = std::min(best_ratio, separable / estimate);
      CHECK(separable <= 4 * estimate);
      CHECK(separable >= estimate);
      const float near_d = float(d), far_d = float(d + 2 * separable);
      CHECK(draw_walls(cam, near_d, far_d, true).near_shown == 64);
      CHECK(draw_walls(cam, near_d, far_d, false).near_shown == 64);
    }
  }
  INFO("smallest separable distance / estimate: from " << best_ratio << " to " << worst_ratio);
  CHECK(best_ratio >= 1);
  CHECK(worst_ratio <= 4);
}

TEST_CASE("depth: coplanar overlapping triangles draw deterministically, ties to the first drawn",
          "[depth][coplanar]") {
  // The rule: a fragment replaces the stored one only if its interpolated depth is strictly
  // less. Coplanar triangles have the same depth up to rounding of the interpolation, so at each
  // pixel the winner is the triangle whose interpolated float depth is smaller, and on an exact
  // tie the one drawn first. That is a function of the triangles and the order alone: the same in
  // every run and on a rasterizer that drew other frames before (after clear).
  constexpr int W = 64, H = 64;
  // A tilted plane: depth = 0.3 + 0.004 x + 0.002 y.
  auto on_plane = [](float x, float y) { return Eigen::Vector3f(x, y, 0.3f + 0.004f * x + 0.002f * y); };
  const std::vector<Eigen::Vector3f> a{on_plane(2, 3), on_plane(60, 10), on_plane(20, 55)};
  const std::vector<Eigen::Vector3f> b{on_plane(5, 50), on_plane(10, 4), on_plane(58, 40)};
  auto render = [&](std::vector<std::pair<std::vector<Eigen::Vector3f>, Eigen::Vector3f>> triangles,
                    rst::rasterizer* reuse = nullptr) {
    rst::rasterizer fresh(W, H);
    rst::rasterizer& r = reuse ? *reuse : fresh;
    r.clear(rst::Buffers::Color | rst::Buffers::Depth);
    for (const auto& [t, c] : triangles) kit_test::draw_screen(r, t, {{0, 1, 2}}, {c, c, c});
    return std::make_pair(r.frame_buffer(), r.depth_buffer());
  };

  SECTION("the same triangle twice: the first drawn wins every pixel") {
    const auto [red_first, d1] = render({{a, red}, {a, green}});
    const auto [green_first, d2] = render({{a, green}, {a, red}});
    int covered = 0;
    for (size_t i = 0; i < red_first.size(); ++i) {
      if (red_first[i].isZero()) continue;
      ++covered;
      REQUIRE(red_first[i] == red);
      REQUIRE(green_first[i] == green);
    }
    CHECK(covered > 500);
  }

  SECTION("two different coplanar triangles: each pixel goes to the strictly smaller depth, ties to the first") {
    const auto [alone_a_color, depth_a] = render({{a, red}});
    const auto [alone_b_color, depth_b] = render({{b, green}});
    const auto [a_then_b, d_ab] = render({{a, red}, {b, green}});
    const auto [b_then_a, d_ba] = render({{b, green}, {a, red}});
    int overlap = 0, ties = 0, wrong = 0;
    for (size_t i = 0; i < a_then_b.size(); ++i) {
      const bool in_a = !alone_a_color[i].isZero(), in_b = !alone_b_color[i].isZero();
      Eigen::Vector3f expected_ab = in_a ? red : Eigen::Vector3f::Zero(), expected_ba = expected_ab;
      if (in_b && (!in_a || depth_b[i] < depth_a[i])) expected_ab = green;
      if (in_b) expected_ba = (in_a && depth_a[i] < depth_b[i]) ? red : green;
      if (in_a && in_b) {
        ++overlap;
        ties += depth_a[i] == depth_b[i];
      }
      wrong += a_then_b[i] != expected_ab;
      wrong += b_then_a[i] != expected_ba;
    }
    INFO(overlap << " overlapping pixels, " << ties << " exact depth ties");
    CHECK(overlap > 500);
    CHECK(wrong == 0);
    SECTION("the same result in another run and on a rasterizer that drew another frame") {
      rst::rasterizer used(W, H);
      kit_test::draw_screen(used, b, {{0, 1, 2}}, {red, red, red});
      CHECK(render({{a, red}, {b, green}}, &used).first == a_then_b);
      CHECK(render({{a, red}, {b, green}}).second == d_ab);
    }
  }
}
