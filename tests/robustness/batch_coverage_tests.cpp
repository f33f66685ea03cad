// The batched exact core (framework/exact/exact_raster_batch.h) against the one-triangle path: the same
// runs of covered pixels, triangle by triangle and in the same order, on random and adversarial
// lists (shared edges, slivers, degenerate, huge, beyond the guard band, NaN and infinite).
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "exact_raster.h"
#include "exact_raster_batch.h"
#include "random_meshes.h"

using Eigen::Vector2d;
using kit_test::screen_triangle;

namespace {

constexpr int width = 40, height = 300;  // tall enough for the narrow path's 256 rows

using run = std::array<long, 4>;  // triangle, row, first pixel, end

struct visited {
  std::vector<run> runs;
  bool threw = false;
};

visited one_at_a_time(const std::vector<screen_triangle>& list) {
  visited out;
  try {
    for (size_t i = 0; i < list.size(); ++i)
      rst::for_each_covered_span(rst::exact_triangle(list[i][0], list[i][1], list[i][2]), width, height,
                                 [&](int y, int x0, int x1) {
                                   out.runs.push_back({long(i), y, x0, x1});
                                 });
  } catch (const std::invalid_argument&) {
    out.threw = true;
  }
  return out;
}

visited batched(const std::vector<screen_triangle>& list) {
  visited out;
  try {
    rst::for_each_covered_span(list.data(), list.size(), width, height, [&](size_t i, int y, int x0, int x1) {
      out.runs.push_back({long(i), y, x0, x1});
    });
  } catch (const std::invalid_argument&) {
    out.threw = true;
  }
  return out;
}

// The lists whose runs differ between the two paths; `runs` counts the runs compared.
int lists_differing(const std::vector<std::vector<screen_triangle>>& lists, long& runs) {
  int differ = 0;
  for (const auto& list : lists) {
    const visited a = one_at_a_time(list), b = batched(list);
    runs += long(a.runs.size());
    differ += a.runs != b.runs || a.threw != b.threw;
  }
  return differ;
}

// Small and tall thin triangles across the image's sides, half on pixel centres, some with the
// widest and tallest boxes the narrow path takes and some just beyond them.
screen_triangle small_triangle(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1), corner_x(-12, 48), corner_y(-270, 300);
  const double widths[] = {0.3, 1, 2.8, 4, 6.5, 8.99, 9.01}, heights[] = {0.3, 3.5, 8, 40, 256.99, 257.01};
  const auto where = u(rng) < 0.5 ? kit_test::grid_vertices::pixel_centres : kit_test::grid_vertices::anywhere;
  const double w = widths[rng() % 7], h = heights[rng() % 6], x = corner_x(rng), y = corner_y(rng);
  screen_triangle t;
  for (auto& p : t) p = {kit_test::place(x + w * u(rng), where), kit_test::place(y + h * u(rng), where)};
  if (u(rng) < 0.2) t = {Vector2d(x, y), Vector2d(x + w, y + h * u(rng)), Vector2d(x + w * u(rng), y + h)};
  return t;
}

// Degenerate, sliver, huge, guard-band and non-finite triangles.
screen_triangle adversarial_triangle(std::mt19937& rng) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const double band = rst::exact::guard_band;
  std::uniform_real_distribution<double> u(0, 30);
  const double x = std::floor(u(rng)) + 0.5, y = std::floor(u(rng)) + 0.5;
  switch (rng() % 12) {
    case 0:
      return {Vector2d(x, y), Vector2d(x + 3, y + 3), Vector2d(x + 6, y + 6)};  // collinear
    case 1:
      return {Vector2d(x, y), Vector2d(x, y), Vector2d(x + 2, y + 1)};  // repeated
    case 2:
      return {Vector2d(x, y), Vector2d(x + 5, y + 1.0 / 1024), Vector2d(x + 2, y)};  // zero after snapping
    case 3:
      return {Vector2d(x - 0.5, y + 1.0 / 256), Vector2d(x + 6, y + 1.0 / 256), Vector2d(x + 2, y + 0.5)};  // sliver
    case 4:
      return {Vector2d(x, y - 0.5), Vector2d(x + 4, y - 0.5), Vector2d(x + 1, y)};  // top edge on a row
    case 5:
      return {Vector2d(-1e5, -1e5), Vector2d(1e5, -1e5 + u(rng)), Vector2d(x, 1e5)};  // huge
    case 6:
      return {Vector2d(-1e9, y), Vector2d(1e9, y + 1), Vector2d(x, y + 3)};  // beyond the band
    case 7:
      return {Vector2d(x, y), Vector2d(band, y), Vector2d(x, y + 2)};  // on the band
    case 8:
      return {Vector2d(x, y), Vector2d(std::nextafter(band, 0.0), y), Vector2d(x + 1, -band)};
    case 9:
      return {Vector2d(x, y), Vector2d(x + 2, nan), Vector2d(x, y + 2)};
    case 10:
      return {Vector2d(-inf, y), Vector2d(x + 2, y), Vector2d(x, y + 2)};
    default:
      return {Vector2d(x + 2, y), Vector2d(x, y), Vector2d(x + 1, y + 3)};  // clockwise
  }
}

}  // namespace

TEST_CASE("the batched core covers what the one-triangle path covers: jittered grids with shared edges",
          "[robustness][batch]") {
  std::mt19937 rng(21);
  const kit_test::grid_vertices kinds[] = {kit_test::grid_vertices::pixel_centres, kit_test::grid_vertices::grid_256,
                                           kit_test::grid_vertices::anywhere};
  std::vector<std::vector<screen_triangle>> lists;
  for (int n = 0; n < 30; ++n) {
    auto grid = kit_test::jittered_grid(width, height, 1.5 + n % 6 * 1.5, kinds[n % 3], rng);
    grid.resize(grid.size() - n % 4);  // every length modulo 4
    lists.push_back(grid);
  }
  long runs = 0;
  CHECK(lists_differing(lists, runs) == 0);
  INFO(runs << " runs compared");
  CHECK(runs > 100000);
}

TEST_CASE("the batched core covers what the one-triangle path covers: random and adversarial lists",
          "[robustness][batch]") {
  std::mt19937 rng(22);
  std::vector<std::vector<screen_triangle>> lists, finite_lists;
  for (int n = 0; n < 300; ++n) {
    std::vector<screen_triangle> list;
    const int length = 1 + n % 23;
    for (int k = 0; k < length; ++k) list.push_back(rng() % 4 ? small_triangle(rng) : adversarial_triangle(rng));
    lists.push_back(list);
    for (int k = 0; k < length; ++k) list[k] = small_triangle(rng);
    finite_lists.push_back(list);
  }
  long runs = 0;
  CHECK(lists_differing(lists, runs) == 0);
  CHECK(lists_differing(finite_lists, runs) == 0);
  INFO(runs << " runs compared");
  CHECK(runs > 20000);
  // A NaN vertex throws at its triangle, after the triangles before it were drawn.
  const std::vector<screen_triangle> with_nan = {
      {Vector2d(1, 1), Vector2d(6, 1), Vector2d(1, 6)},
      {Vector2d(1, 1), Vector2d(6, 1), Vector2d(std::numeric_limits<double>::quiet_NaN(), 6)},
      {Vector2d(10, 1), Vector2d(16, 1), Vector2d(10, 6)},
      {Vector2d(20, 1), Vector2d(26, 1), Vector2d(20, 6)}};
  const visited b = batched(with_nan);
  CHECK(b.threw);
  CHECK(!b.runs.empty());
  CHECK(std::all_of(b.runs.begin(), b.runs.end(), [](const run& r) { return r[0] == 0; }));
}
