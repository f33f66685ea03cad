// The ground truth of anti-aliasing (framework/exact/coverage_area.h): exact pixel coverage by area.
#include <catch2/catch.hpp>

#include <random>

#include "coverage_area.h"
#include "random_meshes.h"

namespace {

constexpr int width = 64, height = 48;

double total(const std::vector<double>& image) {
  double sum = 0;
  for (double v : image) sum += v;
  return sum;
}

// The area of the snapped triangle, in square pixels.
double snapped_area(const rst::snapped_triangle& t) {
  const double u = double(rst::exact::unit);
  return double((t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.x[2] - t.x[0]) * (t.y[1] - t.y[0])) / (2 * u * u);
}

// An independent estimate: the fraction of a k x k grid of points in the pixel that the snapped
// triangle contains (a point on an edge counts half, so the estimate is unbiased).
double grid_estimate(const rst::snapped_triangle& t, int x, int y, int k) {
  double inside = 0;
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i) {
      const double px = x + (i + 0.5) / k, py = y + (j + 0.5) / k;
      double e[3];
      for (int m = 0; m < 3; ++m) {
        const int n = (m + 1) % 3;
        const double ax = t.x[m] / 256.0, ay = t.y[m] / 256.0, bx = t.x[n] / 256.0, by = t.y[n] / 256.0;
        e[m] = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
      }
      if (e[0] >= 0 && e[1] >= 0 && e[2] >= 0) inside += (e[0] == 0 || e[1] == 0 || e[2] == 0) ? 0.5 : 1.0;
    }
  return inside / (k * k);
}

}  // namespace

TEST_CASE("coverage: a pixel split along its diagonal is half covered by each triangle", "[accuracy]") {
  const rst::exact_triangle lower({3, 5}, {4, 5}, {4, 6}), upper({3, 5}, {4, 6}, {3, 6});
  CHECK(rst::pixel_coverage(lower.part(0), 3, 5) == Approx(0.5).margin(1e-12));
  CHECK(rst::pixel_coverage(upper.part(0), 3, 5) == Approx(0.5).margin(1e-12));
  // Neighbours get nothing: the triangles end exactly on the pixel's sides.
  CHECK(rst::pixel_coverage(lower.part(0), 4, 5) == 0.0);
  CHECK(rst::pixel_coverage(lower.part(0), 3, 4) == 0.0);
}

TEST_CASE("coverage: a small triangle inside one pixel covers its own area there", "[accuracy]") {
  // Legs of 0.5 and 0.25 pixel: area 1/16.
  const rst::exact_triangle t({10.25, 7.25}, {10.75, 7.25}, {10.25, 7.5});
  CHECK(rst::pixel_coverage(t.part(0), 10, 7) == Approx(1.0 / 16).margin(1e-12));
  const std::vector<double> image = rst::coverage_image({t}, width, height);
  CHECK(total(image) == Approx(1.0 / 16).margin(1e-12));
}

TEST_CASE("coverage: the winding does not matter", "[accuracy]") {
  const rst::exact_triangle ccw({1.1, 2.3}, {20.7, 5.9}, {7.2, 30.4}), cw({1.1, 2.3}, {7.2, 30.4}, {20.7, 5.9});
  CHECK(rst::coverage_image({ccw}, width, height) == rst::coverage_image({cw}, width, height));
}

TEST_CASE("coverage: summed over the image, a triangle inside it covers exactly its snapped area", "[accuracy]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(0.0, width), y(0.0, height);
  for (int i = 0; i < 200; ++i) {
    const rst::exact_triangle t({x(rng), y(rng)}, {x(rng), y(rng)}, {x(rng), y(rng)});
    if (t.empty()) continue;
    INFO("triangle " << i);
    CHECK(total(rst::coverage_image({t}, width, height)) == Approx(snapped_area(t.part(0))).epsilon(1e-9).margin(1e-9));
  }
}

TEST_CASE("coverage: a tessellation covers every pixel exactly once, whatever its vertices", "[accuracy]") {
  std::mt19937 rng(5);
  for (const auto where : {kit_test::grid_vertices::pixel_centres, kit_test::grid_vertices::anywhere}) {
    std::vector<rst::exact_triangle> triangles;
    for (const kit_test::screen_triangle& t : kit_test::jittered_grid(width, height, 3.7, where, rng))
      triangles.emplace_back(t[0], t[1], t[2]);
    const std::vector<double> image = rst::coverage_image(triangles, width, height);
    double worst = 0;
    for (double v : image) worst = std::max(worst, std::abs(v - 1.0));
    CHECK(worst < 1e-9);
  }
}

TEST_CASE("coverage: agrees with a 64 x 64 grid of points in every pixel of random triangles", "[accuracy]") {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> x(0.0, 12.0), y(0.0, 12.0);
  double worst = 0, sum = 0;
  int pixels = 0;
  for (int i = 0; i < 40; ++i) {
    const rst::exact_triangle t({x(rng), y(rng)}, {x(rng), y(rng)}, {x(rng), y(rng)});
    if (t.empty()) continue;
    for (int py = 0; py < 12; ++py)
      for (int px = 0; px < 12; ++px) {
        const double d = std::abs(rst::pixel_coverage(t.part(0), px, py) - grid_estimate(t.part(0), px, py, 64));
        worst = std::max(worst, d);
        sum += d;
        ++pixels;
      }
  }
  // A 64 x 64 grid misjudges at most the points within half a spacing of the three edges: about
  // 3 * 64 * 1.5 points of 4096 in the worst case; on average far fewer.
  CHECK(worst < 0.06);
  CHECK(sum / pixels < 0.002);
}

TEST_CASE("coverage: clipping the unit square by half-planes", "[accuracy]") {
  const rst::half_plane left_half{-1, 0, 0.5};   // x <= 0.5
  const rst::half_plane lower_half{0, -1, 0.5};  // y <= 0.5
  const rst::half_plane nowhere{0, 0, -1};
  CHECK(rst::unit_square_area_inside(&left_half, 1) == Approx(0.5));
  const rst::half_plane both[2] = {left_half, lower_half};
  CHECK(rst::unit_square_area_inside(both, 2) == Approx(0.25));
  CHECK(rst::unit_square_area_inside(&nowhere, 1) == 0.0);
  CHECK(rst::unit_square_area_inside(nullptr, 0) == 1.0);
}
