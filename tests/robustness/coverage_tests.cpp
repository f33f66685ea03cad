// Hard cases of triangle coverage for the exact core (framework/exact/exact_raster.h), each with its
// answer: docs/instructors/robustness.md lists them with the rule that decides each.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "overdraw.h"
#include "random_meshes.h"
#include "support/geometry.h"

using Eigen::Vector2d;
using kit_test::overdraw;

namespace {

// The quad [x0, x1] x [y0, y1] as two triangles sharing the diagonal (x0, y0)-(x1, y1).
void draw_quad(overdraw& o, double x0, double y0, double x1, double y1) {
  o.draw({x0, y0}, {x1, y0}, {x1, y1});
  o.draw({x0, y0}, {x1, y1}, {x0, y1});
}

// Pixels whose count differs from expected(x, y), with the picture when there are any.
template <class Expected>
void check_counts(const overdraw& o, Expected&& expected) {
  int wrong = 0;
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) wrong += o.at(x, y) != expected(x, y);
  INFO("coverage counts, top row first:\n" << o.ascii());
  CHECK(wrong == 0);
}

bool in_range(int v, int lo, int hi) { return v >= lo && v <= hi; }

// The square [lo, hi]^2 split along its diagonal, which runs along y = x through pixel centres:
// every pixel of a 64 x 48 image covered once, the diagonal's pixels by the lower-right triangle
// (the diagonal is its left edge).
void check_split_square(double lo, double hi) {
  overdraw lower(64, 48), both(64, 48);
  const Vector2d a(lo, lo), b(hi, hi), right(hi, lo), left(lo, hi);
  lower.draw(a, right, b);
  both.draw(a, right, b);
  both.draw(a, b, left);
  CHECK(both.count_not(1) == 0);
  int wrong = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) wrong += lower.at(x, y) != (x >= y ? 1 : 0);
  INFO("the lower-right triangle, top row first:\n" << lower.ascii());
  CHECK(wrong == 0);
}

// 200 random triangles, vertices from pick(rng): coverage of a 32 x 32 image against the
// geometry for every pixel whose centre is farther than 0.01 pixel from an edge (snapping moves an
// edge by less than 1/256 pixel).
template <class Pick>
void check_against_geometry(std::mt19937& rng, Pick&& pick) {
  int wrong = 0, compared = 0;
  for (int n = 0; n < 200; ++n) {
    const kit_test::screen_triangle t = pick(rng);
    overdraw o(32, 32);
    o.draw(t[0], t[1], t[2]);
    const std::vector<Vector2d> polygon(t.begin(), t.end());
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        const double margin = kit_test::signed_margin(polygon, {x + 0.5, y + 0.5});
        if (std::abs(margin) < 0.01) continue;
        ++compared;
        wrong += o.at(x, y) != (margin > 0 ? 1 : 0);
      }
  }
  INFO(compared << " pixels compared");
  CHECK(compared > 10000);
  CHECK(wrong == 0);
}

}  // namespace

TEST_CASE("a quad whose edges run through pixel centres: left and top edges in, right and bottom out",
          "[robustness][fill_rule]") {
  overdraw o(10, 8);
  draw_quad(o, 2.5, 1.5, 6.5, 4.5);
  // Centres x + 0.5 in [2.5, 6.5): columns 2..5; centres y + 0.5 in (1.5, 4.5]: rows 2..4.
  check_counts(o, [](int x, int y) { return in_range(x, 2, 5) && in_range(y, 2, 4) ? 1 : 0; });
  CHECK(o.at(2, 4) == 1);  // the top-left corner's centre is on the left and the top edge
  CHECK(o.at(6, 3) == 0);  // on the right edge
  CHECK(o.at(3, 1) == 0);  // on the bottom edge
}

TEST_CASE(
    "a square split along a diagonal through centres covers each pixel once, and the diagonal's pixels "
    "belong to the triangle to its right",
    "[robustness][fill_rule]") {
  overdraw lower(10, 10), upper(10, 10);
  lower.draw({1.5, 1.5}, {7.5, 1.5}, {7.5, 7.5});  // its diagonal edge (7.5, 7.5) -> (1.5, 1.5) runs down: left
  upper.draw({1.5, 1.5}, {7.5, 7.5}, {1.5, 7.5});  // its diagonal edge runs up: right, excluded
  overdraw both(10, 10);
  draw_quad(both, 1.5, 1.5, 7.5, 7.5);
  // Columns 1..6 (left edge x = 1.5 in), rows 2..7 (top edge y = 7.5 in, bottom y = 1.5 out).
  check_counts(both, [](int x, int y) { return in_range(x, 1, 6) && in_range(y, 2, 7) ? 1 : 0; });
  for (int i = 2; i <= 6; ++i) {
    INFO("diagonal pixel " << i);
    CHECK(lower.at(i, i) == 1);
    CHECK(upper.at(i, i) == 0);
  }
}

TEST_CASE("a fan of six triangles around a vertex on a pixel centre covers that pixel exactly once",
          "[robustness][fill_rule]") {
  const Vector2d c(8.5, 8.5);
  overdraw o(17, 17);
  std::vector<overdraw> each(6, overdraw(17, 17));
  std::vector<Vector2d> hexagon;
  for (int k = 0; k < 6; ++k) hexagon.push_back(c + 6.0 * Vector2d(std::cos(k * M_PI / 3), std::sin(k * M_PI / 3)));
  for (int k = 0; k < 6; ++k) {
    o.draw(c, hexagon[k], hexagon[(k + 1) % 6]);
    each[k].draw(c, hexagon[k], hexagon[(k + 1) % 6]);
  }
  CHECK(o.at(8, 8) == 1);
  // At the shared vertex both of a triangle's edges through it must be top or left: only for the
  // triangle between the spokes at 300 and 0 degrees (leaving the centre downwards, arriving from
  // the right).
  CHECK(each[5].at(8, 8) == 1);
  // The spokes at 0 and 180 degrees run along the row of centres y = 8.5: each pixel once.
  int wrong = 0;
  for (int y = 0; y < 17; ++y)
    for (int x = 0; x < 17; ++x) {
      const double margin = kit_test::signed_margin(hexagon, {x + 0.5, y + 0.5});
      if (std::abs(margin) < 0.01) continue;  // on the hexagon's outline: snapping decides
      wrong += o.at(x, y) != (margin > 0 ? 1 : 0);
    }
  INFO(o.ascii());
  CHECK(wrong == 0);
  int above_one = 0;
  for (int v : o.count) above_one += v > 1;
  CHECK(above_one == 0);
}

TEST_CASE("hundreds of jittered triangulated grids cover every pixel, and every sample, exactly once",
          "[robustness][mesh]") {
  std::mt19937 rng(4);
  const rst::exact_samples four(rst::sample_pattern::standard(4));
  std::uniform_real_distribution<double> cell(1.5, 12.0);
  int grids = 0, triangles = 0, pixels = 0, wrong = 0;
  for (int g = 0; g < 400; ++g) {
    // Half the grids with every vertex on a pixel centre, the others anywhere (snapping moves them).
    const auto where = g % 2 ? kit_test::grid_vertices::pixel_centres : kit_test::grid_vertices::anywhere;
    const auto mesh = kit_test::jittered_grid(40, 32, cell(rng), where, rng);
    overdraw o(40, 32), samples(40, 32, 4);
    for (const auto& t : mesh) {
      o.draw(t[0], t[1], t[2]);
      if (g % 8 == 0) samples.draw(t[0], t[1], t[2], four);
    }
    ++grids;
    triangles += int(mesh.size());
    pixels += int(o.count.size());
    const int bad = o.count_not(1) + (g % 8 == 0 ? samples.count_not(1) : 0);
    if (bad && !wrong) UNSCOPED_INFO("grid " << g << ":\n" << o.ascii());
    wrong += bad;
  }
  INFO(grids << " grids, " << triangles << " triangles, " << pixels << " pixels");
  CHECK(wrong == 0);
}

TEST_CASE("edges just either side of a snapping tie: included or excluded as the snapped edge says",
          "[robustness][snapping]") {
  // A coordinate halfway between two grid points rounds to the even one: 2.5 + 1/512 is 640.5
  // units and snaps to 640 = 2.5, onto the centres of column 2; a hair more snaps to 641.
  const double tie = 2.5 + 1.0 / 512, above = std::nextafter(float(tie), 10.0f),
               below = std::nextafter(float(tie), 0.0f);
  auto column_2 = [](double left) {
    overdraw o(8, 4);
    draw_quad(o, left, 0.25, 5.75, 3.75);
    return o.at(2, 1);
  };
  CHECK(column_2(below) == 1);  // snaps to 2.5: on the left edge, included
  CHECK(column_2(tie) == 1);    // the tie rounds to even: 2.5, included
  CHECK(column_2(above) == 0);  // snaps to 2.5 + 1/256: right of the centre, excluded
  // A right edge: the centre is excluded on it, included once the edge snaps past it.
  auto column_5 = [](double right) {
    overdraw o(8, 4);
    draw_quad(o, 0.25, 0.25, right, 3.75);
    return o.at(5, 1);
  };
  const double right_tie = 5.5 + 1.0 / 512;
  CHECK(column_5(std::nextafter(float(right_tie), 0.0f)) == 0);
  CHECK(column_5(right_tie) == 0);
  CHECK(column_5(std::nextafter(float(right_tie), 10.0f)) == 1);
  // 2.5 + 3/512 is 641.5 units: the tie rounds to 642, away from the centre.
  CHECK(column_2(2.5 + 3.0 / 512) == 0);
  // Rows: a top edge at 2.5 - 1/512 (639.5 units) snaps to 640 = 2.5: row 2 in; a hair lower, out.
  auto row_2 = [](double top) {
    overdraw o(4, 8);
    draw_quad(o, 0.25, 0.25, 3.75, top);
    return o.at(1, 2);
  };
  const double top_tie = 2.5 - 1.0 / 512;
  CHECK(row_2(top_tie) == 1);
  CHECK(row_2(std::nextafter(float(top_tie), 10.0f)) == 1);
  CHECK(row_2(std::nextafter(float(top_tie), 0.0f)) == 0);
}

TEST_CASE("triangles with zero area after snapping draw nothing", "[robustness][snapping]") {
  overdraw o(16, 16);
  // (9, 9 + 1/1024) snaps onto (9, 9): the three vertices become collinear.
  o.draw({1, 1}, {5, 5}, {9, 9 + 1.0 / 1024});
  // All three vertices within 1/512 of the centre (3.5, 3.5) snap onto it.
  o.draw({3.5, 3.5}, {3.5 + 1.0 / 1024, 3.5}, {3.5, 3.5 + 1.0 / 1024});
  // A triangle 1/1024 pixel high along the row of centres y = 5.5.
  o.draw({0.2, 5.5}, {15.8, 5.5}, {8, 5.5 + 1.0 / 1024});
  CHECK(o.total() == 0);
}

TEST_CASE("slivers that cover no sample draw nothing, and one with a top edge on a row of centres covers that row",
          "[robustness][sliver]") {
  overdraw o(64, 8);
  // Between the rows of centres y = 2.5 and 3.5.
  o.draw({0.2, 2.6}, {63.7, 2.9}, {0.3, 2.75});
  // 1/256 above the centres of row 2.
  o.draw({0.1, 2.5 + 1.0 / 256}, {63.9, 2.5 + 1.0 / 256}, {32, 2.5 + 3.0 / 256});
  // Its bottom edge exactly on the centres of row 5: a bottom edge excludes them.
  o.draw({0.1, 5.5}, {63.9, 5.5}, {32, 5.75});
  CHECK(o.total() == 0);
  // The same sliver upside down, its top edge on those centres: columns 0..63 of row 5, once.
  o.draw({0.1, 5.5}, {32, 5.25}, {63.9, 5.5});
  check_counts(o, [](int x, int y) { return y == 5 ? 1 : 0; });
}

TEST_CASE("collinear and repeated vertices draw nothing, even on pixel centres", "[robustness][degenerate]") {
  overdraw o(16, 16);
  o.draw({1.5, 1.5}, {4.5, 4.5}, {8.5, 8.5});
  o.draw({8.5, 8.5}, {1.5, 1.5}, {4.5, 4.5});
  o.draw({3, 3}, {3, 3}, {9, 2});
  o.draw({6.5, 6.5}, {6.5, 6.5}, {6.5, 6.5});
  o.draw({0.5, 3.5}, {15.5, 3.5}, {7.5, 3.5});
  CHECK(o.total() == 0);
}

TEST_CASE("triangles 1e5 pixels large: coverage inside the image is exact, nothing overflows", "[robustness][large]") {
  SECTION("a quad 2e5 pixels wide split along the diagonal y = x through the centres") {
    check_split_square(-99999.5, 100000.5);
  }
  SECTION("random triangles with vertices up to 1e5 pixels away agree with the geometry") {
    std::mt19937 rng(7);
    check_against_geometry(rng, [](std::mt19937& r) {
      return kit_test::random_triangle(-1e5, 1e5, kit_test::grid_vertices::anywhere, r);
    });
  }
}

TEST_CASE("triangles beyond the guard band are clipped to it: exact inside the image, watertight",
          "[robustness][large][clip]") {
  REQUIRE(rst::exact::guard_band < 1e7);
  SECTION("a quad 2e8 pixels wide split along the diagonal y = x through the centres") {
    check_split_square(-1e8, 1e8);
  }
  SECTION("a fan of far triangles around a vertex in the image covers every pixel once") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> angle(0, 2 * M_PI / 7), radius(1e6, 1e9);
    for (int round = 0; round < 20; ++round) {
      const Vector2d c(20.3 + round, 17.7);
      std::vector<Vector2d> rim;
      for (int k = 0; k < 7; ++k) {
        const double phi = k * 2 * M_PI / 7 + angle(rng), r = radius(rng);
        rim.push_back(c + r * Vector2d(std::cos(phi), std::sin(phi)));
      }
      overdraw o(48, 40);
      for (int k = 0; k < 7; ++k) o.draw(c, rim[k], rim[(k + 1) % 7]);
      INFO("round " << round << ":\n" << o.ascii());
      CHECK(o.count_not(1) == 0);
    }
  }
  SECTION("random triangles with vertices up to 1e9 pixels away agree with the geometry") {
    std::mt19937 rng(13);
    check_against_geometry(rng, [](std::mt19937& r) {
      auto t = kit_test::random_triangle(-1e9, 1e9, kit_test::grid_vertices::anywhere, r);
      t[0] = {std::fmod(t[0].x(), 40.0), std::fmod(t[0].y(), 40.0)};  // one vertex near the image
      return t;
    });
  }
}

TEST_CASE("clockwise and counter-clockwise triangles cover the same pixels and samples", "[robustness][winding]") {
  std::mt19937 rng(5);
  const rst::exact_samples eight(rst::sample_pattern::standard(8));
  int differ = 0;
  for (int n = 0; n < 500; ++n) {
    const auto where = n % 2 ? kit_test::grid_vertices::pixel_centres : kit_test::grid_vertices::anywhere;
    const auto t = kit_test::random_triangle(-4, 36, where, rng);
    overdraw ccw(32, 32), cw(32, 32), ccw8(32, 32, 8), cw8(32, 32, 8);
    ccw.draw(t[0], t[1], t[2]);
    cw.draw(t[0], t[2], t[1]);
    ccw8.draw(t[1], t[2], t[0], eight);
    cw8.draw(t[2], t[1], t[0], eight);
    differ += ccw.count != cw.count || ccw8.count != cw8.count;
  }
  CHECK(differ == 0);
}

// Whether the traversal (for_each_covered_pixel for the centre, for_each_covered_sample for other
// patterns) differs from a plain loop over all pixels and samples of a 45 x 37 image with the same
// snapped edge functions.
bool traversal_differs(const rst::exact_triangle& e, const rst::exact_samples& s, bool centre) {
  overdraw fast(45, 37, s.count()), plain(45, 37, s.count());
  if (centre)
    rst::for_each_covered_pixel(e, 45, 37, [&](int x, int y) { ++fast.at(x, y); });
  else
    rst::for_each_covered_sample(e, s, 45, 37, [&](int x, int y, int k) { ++fast.at(x, y, k); });
  for (int p = 0; p < e.part_count(); ++p) {
    rst::exact_detail::edge edges[3];
    rst::exact_detail::make_edges(e.part(p), edges);
    for (int y = 0; y < 37; ++y)
      for (int x = 0; x < 45; ++x)
        for (int k = 0; k < s.count(); ++k) {
          const int64_t X = x * rst::exact::unit + s.x[k], Y = y * rst::exact::unit + s.y[k];
          if (edges[0].at(X, Y) >= 0 && edges[1].at(X, Y) >= 0 && edges[2].at(X, Y) >= 0) ++plain.at(x, y, k);
        }
  }
  return fast.count != plain.count;
}

TEST_CASE("block traversal gives what testing every sample gives", "[robustness][traversal]") {
  // The fast path (8 x 8 blocks rejected, filled or tested) against a plain loop.
  std::mt19937 rng(3);
  const rst::exact_samples centre(rst::sample_pattern::center()), grid(rst::sample_pattern::grid(2));
  int differ = 0;
  for (int n = 0; n < 1000; ++n) {
    const auto t = kit_test::random_triangle(-10, 50 + n % 5 * 10, kit_test::grid_vertices::anywhere, rng);
    const rst::exact_triangle e(t[0], t[1], t[2]);
    differ += traversal_differs(e, centre, true) + traversal_differs(e, grid, false);
  }
  CHECK(differ == 0);
}

TEST_CASE("narrow triangles (rows in 32 bits) give what testing every sample gives", "[robustness][traversal]") {
  // Pixel boxes up to narrow_width x narrow_height are traversed row by row with 32-bit edge
  // functions: small and tall thin triangles, across the image's sides, half with vertices on
  // pixel centres (ties), and the widest and tallest boxes the path takes, steep both ways.
  std::mt19937 rng(11);
  const rst::exact_samples centre(rst::sample_pattern::center());
  std::uniform_real_distribution<double> u(0, 1), corner_x(-12, 50), corner_y(-300, 45);
  const double widths[] = {0.3, 1, 2.8, 4, 6.5, 8.99}, heights[] = {0.3, 3.5, 8, 40, 256.99};
  int differ = 0, narrow = 0;
  for (int n = 0; n < 3000; ++n) {
    const auto where = n % 2 ? kit_test::grid_vertices::pixel_centres : kit_test::grid_vertices::anywhere;
    const double w = widths[n % 6], h = heights[n / 6 % 5], x = corner_x(rng),
                 y = h > 40 ? corner_y(rng) : corner_y(rng) / 8;
    kit_test::screen_triangle t;
    for (auto& p : t) p = {kit_test::place(x + w * u(rng), where), kit_test::place(y + h * u(rng), where)};
    if (n % 10 == 0) t = {Vector2d(x, y), Vector2d(x + w, y + h * u(rng)), Vector2d(x + w * u(rng), y + h)};
    const rst::exact_triangle e(t[0], t[1], t[2]);
    constexpr int32_t c = int32_t(rst::exact::unit / 2);
    narrow += !e.empty() && rst::exact_detail::is_narrow(rst::exact_detail::pixel_box_of(e.part(0), c, c, c, c));
    differ += traversal_differs(e, centre, true);
  }
  INFO(narrow << " of 3000 triangles took the narrow path");
  CHECK(narrow > 2000);
  CHECK(differ == 0);
}

TEST_CASE("NaN and infinite vertices are rejected with an error naming the vertex, and nothing is drawn",
          "[robustness][input]") {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(rst::exact_triangle({1, 1}, {nan, 2}, {3, 1}), Catch::Contains("vertex 1"));
  CHECK_THROWS_AS(rst::exact_triangle({1, 1}, {2, 2}, {3, -inf}), std::invalid_argument);
  CHECK_THROWS_WITH(rst::exact_triangle({inf, 1}, {2, 2}, {3, 1}),
                    Catch::Contains("vertex 0") && Catch::Contains("inf"));
  const Eigen::Vector3f v[3] = {{1, 1, 0}, {2, 2, 0}, {std::numeric_limits<float>::quiet_NaN(), 1, 0}};
  CHECK_THROWS_WITH(rst::exact_triangle(v), Catch::Contains("vertex 2") && Catch::Contains("NaN"));
  overdraw o(8, 8);
  CHECK_THROWS(o.draw({1, 1}, {6, 1}, {nan, nan}));
  CHECK(o.total() == 0);
}
