// computeBarycentric2D (framework/course/barycentric.h) at vertices and on edges, for ordinary and thin
// triangles. Stated tolerance: 2^-22 (about 2.4e-7, two float steps at 1). At a vertex the
// coordinates are (1, 0, 0) in some order, on an edge the opposite coordinate is 0, they sum to 1
// and each is in [0, 1], all within the tolerance. The function works in double and rounds once to
// float, so the error is the float rounding of each coordinate (up to 2^-25 for a coordinate near
// 1) plus the rounding of the sum; the thin triangles show that it does not grow with the aspect
// ratio.
//
// The test points must lie exactly on the edges: vertex coordinates are multiples of a power of
// two, small enough that the points a + k/16 (b - a) are floats (checked).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "barycentric.h"

namespace {

constexpr double tolerance = 0x1p-22;

struct triangle_case {
  const char* name;
  Eigen::Vector3f v[3];
};

struct worst_error {
  double sum = 0, range = 0, zero = 0, one = 0;
};

void check_point(const triangle_case& t, const Eigen::Vector2d& p, int zero_coordinate, int one_coordinate,
                 worst_error& worst) {
  const auto [alpha, beta, gamma] = computeBarycentric2D(float(p.x()), float(p.y()), t.v);
  const double c[3] = {alpha, beta, gamma};
  const double sum_error = std::abs(c[0] + c[1] + c[2] - 1);
  double range_error = 0;
  for (double x : c) range_error = std::max({range_error, -x, x - 1});
  worst.sum = std::max(worst.sum, sum_error);
  worst.range = std::max(worst.range, range_error);
  if (zero_coordinate >= 0) worst.zero = std::max(worst.zero, std::abs(c[zero_coordinate]));
  if (one_coordinate >= 0) worst.one = std::max(worst.one, std::abs(c[one_coordinate] - 1));
  if (sum_error > tolerance || range_error > tolerance ||
      (zero_coordinate >= 0 && std::abs(c[zero_coordinate]) > tolerance) ||
      (one_coordinate >= 0 && std::abs(c[one_coordinate] - 1) > tolerance)) {
    INFO(t.name << ": at (" << p.x() << ", " << p.y() << ") got (" << alpha << ", " << beta << ", " << gamma << ")");
    CHECK(sum_error <= tolerance);
    CHECK(range_error <= tolerance);
  }
}

}  // namespace

TEST_CASE("barycentric coordinates at vertices and on edges, for ordinary and thin triangles", "[barycentric]") {
  const triangle_case cases[] = {
      {"ordinary", {{1.5f, 2.25f, 0}, {60.75f, 10.5f, 0}, {20.125f, 55.5f, 0}}},
      {"clockwise", {{1.5f, 2.25f, 0}, {20.125f, 55.5f, 0}, {60.75f, 10.5f, 0}}},
      // Aspect (height / base) about 1e-4, 1e-6 and 1e-7, in both orientations.
      {"thin 1e-4", {{0, 0, 0}, {100, 0, 0}, {37, 41 * 0x1p-12f, 0}}},
      {"thin 1e-4 sloped", {{1, 2, 0}, {97, 98.03125f, 0}, {49, 50.0234375f, 0}}},
      {"thin 1e-6", {{0, 0, 0}, {15, 0, 0}, {5, 15 * 0x1p-20f, 0}}},
      {"thin 1e-7 vertical", {{0, 0, 0}, {0x1p-20f, 6, 0}, {0, 12, 0}}},
      {"far from the origin", {{1024, 2048, 0}, {1100, 2048, 0}, {1030, 2049, 0}}},
  };
  worst_error worst;
  int points = 0;
  for (const triangle_case& t : cases) {
    const double area = (double(t.v[1].x()) - t.v[0].x()) * (double(t.v[2].y()) - t.v[0].y()) -
                        (double(t.v[2].x()) - t.v[0].x()) * (double(t.v[1].y()) - t.v[0].y());
    REQUIRE(area != 0);
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector2d a = t.v[i].head<2>().cast<double>(), b = t.v[(i + 1) % 3].head<2>().cast<double>();
      check_point(t, a, -1, i, worst);  // the vertex: coordinate i is 1
      ++points;
      for (int k = 1; k < 16; ++k) {
        const Eigen::Vector2d p = a + (k / 16.0) * (b - a);
        INFO(t.name << ": edge point " << p.transpose() << " must be a float");
        REQUIRE(double(float(p.x())) == p.x());
        REQUIRE(double(float(p.y())) == p.y());
        check_point(t, p, (i + 2) % 3, -1, worst);  // on edge i -> i+1 the opposite coordinate is 0
        ++points;
      }
    }
  }
  INFO(points << " points; largest |sum - 1| " << worst.sum << ", largest excursion out of [0, 1] " << worst.range
              << ", largest coordinate that should be 0: " << worst.zero << ", largest |c - 1| at a vertex "
              << worst.one << " (tolerance " << tolerance << ")");
  CHECK(worst.sum <= tolerance);
  CHECK(worst.range <= tolerance);
  CHECK(worst.zero <= tolerance);
  CHECK(worst.one <= tolerance);
}

TEST_CASE("barycentric coordinates inside thin triangles match the exact ones within the tolerance", "[barycentric]") {
  // Random float points inside (or, after rounding to float, a hair outside) triangles of aspect
  // 1e-2 to 1e-6 (the rounded vertices may change the aspect a little, not the point of the test); the oracle evaluates
  // the same formula in long double (64-bit mantissa) for the float point itself, so the rounding of the point does not
  // count against the function.
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> unit(0, 1);
  double worst = 0, worst_sum = 0;
  // Along x, and sloped at 37 degrees: there the edge-function products are 1e4 times the area
  // for aspect 1e-4, so float arithmetic would lose four digits.
  const double c37 = std::cos(37 * M_PI / 180), s37 = std::sin(37 * M_PI / 180);
  for (double aspect : {1e-2, 1e-4, 1e-6})
    for (bool sloped : {false, true}) {
      auto place = [&](double along, double across) -> Eigen::Vector3f {
        if (!sloped) return Eigen::Vector3f(float(3 + along), float(5 + across), 0);
        return Eigen::Vector3f(float(3 + along * c37 - across * s37), float(5 + along * s37 + across * c37), 0);
      };
      const Eigen::Vector3f v[3] = {place(0, 0), place(800, 800 * aspect), place(408, 1000 * aspect)};
      for (int n = 0; n < 1000; ++n) {
        double s = unit(rng), t = unit(rng);
        if (s + t > 1) s = 1 - s, t = 1 - t;
        const Eigen::Vector2d a = v[0].head<2>().cast<double>(), b = v[1].head<2>().cast<double>(),
                              c = v[2].head<2>().cast<double>();
        const Eigen::Vector2f p = (a + s * (b - a) + t * (c - a)).cast<float>();
        using ld = long double;
        auto cross = [](ld ax, ld ay, ld bx, ld by) { return ax * by - ay * bx; };
        const ld area =
            cross(ld(v[1].x()) - v[0].x(), ld(v[1].y()) - v[0].y(), ld(v[2].x()) - v[0].x(), ld(v[2].y()) - v[0].y());
        const ld exact_alpha =
            cross(ld(v[1].x()) - p.x(), ld(v[1].y()) - p.y(), ld(v[2].x()) - p.x(), ld(v[2].y()) - p.y()) / area;
        const ld exact_beta =
            cross(ld(v[2].x()) - p.x(), ld(v[2].y()) - p.y(), ld(v[0].x()) - p.x(), ld(v[0].y()) - p.y()) / area;
        const auto [alpha, beta, gamma] = computeBarycentric2D(p.x(), p.y(), v);
        const double e = double(std::max({std::abs(alpha - exact_alpha), std::abs(beta - exact_beta),
                                          std::abs(gamma - (1 - exact_alpha - exact_beta))}));
        worst = std::max(worst, e);
        worst_sum = std::max(worst_sum, std::abs(double(alpha) + beta + gamma - 1));
      }
    }
  INFO("6000 points; largest error against the exact coordinates " << worst << ", largest |sum - 1| " << worst_sum
                                                                   << " (tolerance " << tolerance << ")");
  CHECK(worst <= tolerance);
  CHECK(worst_sum <= tolerance);
}

TEST_CASE("barycentric coordinates of a zero-area triangle are NaN, never a finite guess", "[barycentric]") {
  const Eigen::Vector3f collinear[3] = {{0, 0, 0}, {1, 1, 0}, {3, 3, 0}};
  const auto [alpha, beta, gamma] = computeBarycentric2D(1, 1, collinear);
  CHECK(std::isnan(alpha));
  CHECK(std::isnan(beta));
  CHECK(std::isnan(gamma));
}
