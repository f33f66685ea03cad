#include "exact_raster.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <utility>

namespace rst {

namespace {

struct point {
  double x, y;
};

// Sutherland-Hodgman against the guard band's four sides, in double precision. Each polygon
// vertex records what the edge leaving it lies on: an original edge (0..2) or a side of the band
// (3). A crossing is always computed from the original edge's end points taken in a fixed order,
// so two triangles sharing an edge get the same new vertices on it and stay watertight.
class guard_band_clipper {
 public:
  explicit guard_band_clipper(const point (&v)[3]) {
    for (int k = 0; k < 3; ++k) {
      original[k][0] = v[k];
      original[k][1] = v[(k + 1) % 3];
      if (std::make_pair(original[k][0].x, original[k][0].y) > std::make_pair(original[k][1].x, original[k][1].y))
        std::swap(original[k][0], original[k][1]);
      poly[k] = v[k];
      on[k] = k;
    }
    n = 3;
    for (int axis = 0; axis < 2; ++axis)
      for (double side : {-exact::guard_band, exact::guard_band}) clip(axis, side);
  }

  int n = 0;
  point poly[9];

 private:
  static double coord(const point& p, int axis) { return axis == 0 ? p.x : p.y; }
  static bool inside(const point& p, int axis, double side) {
    return side < 0 ? coord(p, axis) >= side : coord(p, axis) <= side;
  }

  point crossing(int edge, const point& from, const point& to, int axis, double side) const {
    const point& a = edge < 3 ? original[edge][0] : from;
    const point& b = edge < 3 ? original[edge][1] : to;
    const double t = (side - coord(a, axis)) / (coord(b, axis) - coord(a, axis));
    return axis == 0 ? point{side, a.y + t * (b.y - a.y)} : point{a.x + t * (b.x - a.x), side};
  }

  void clip(int axis, double side) {
    point out[9];
    int out_on[9], m = 0;
    for (int i = 0; i < n; ++i) {
      const point& p = poly[i];
      const point& q = poly[(i + 1) % n];
      const bool p_in = inside(p, axis, side), q_in = inside(q, axis, side);
      if (p_in) out[m] = p, out_on[m++] = on[i];
      if (p_in != q_in) {
        out[m] = crossing(on[i], p, q, axis, side);
        out_on[m++] = p_in ? 3 : on[i];  // leaving: along the band's side; entering: along the edge
      }
    }
    n = m;
    std::copy(out, out + m, poly);
    std::copy(out_on, out_on + m, on);
  }

  point original[3][2];
  int on[9];
};

}  // namespace

void exact_triangle::clip_or_reject(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d* v[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k)
    if (!v[k]->allFinite())
      throw std::invalid_argument(
          fmt::format("exact_triangle: vertex {} is ({}, {}); NaN and infinite coordinates cannot be rasterized", k,
                      v[k]->x(), v[k]->y()));
  const point corners[3] = {{a.x(), a.y()}, {b.x(), b.y()}, {c.x(), c.y()}};
  const guard_band_clipper clipped(corners);
  // The clipped polygon is convex; its fan keeps the polygon's orientation. A fan triangle that
  // snapping turns over (only possible next to a vertex on the band, far outside any image) is
  // dropped rather than drawn twice.
  const double area = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
  const int64_t sign = area > 0 ? 1 : area < 0 ? -1 : 0;
  if (sign == 0) return;
  const int64_t x0 = exact::snap(clipped.poly[0].x), y0 = exact::snap(clipped.poly[0].y);
  for (int i = 1; i + 1 < clipped.n; ++i) {
    const int64_t x[3] = {x0, exact::snap(clipped.poly[i].x), exact::snap(clipped.poly[i + 1].x)};
    const int64_t y[3] = {y0, exact::snap(clipped.poly[i].y), exact::snap(clipped.poly[i + 1].y)};
    add_part(x, y, sign);
  }
}

exact_samples::exact_samples(const sample_pattern& pattern) {
  if (pattern.count() < 1) throw std::invalid_argument("exact_samples: the pattern has no sample");
  for (const Eigen::Vector2f& o : pattern.offsets) {
    if (!(o.x() >= 0 && o.x() <= 1 && o.y() >= 0 && o.y() <= 1))
      throw std::invalid_argument(
          fmt::format("exact_samples: offset ({}, {}) of pattern '{}' is not in [0, 1]", o.x(), o.y(), pattern.name));
    x.push_back(int32_t(exact::snap(o.x())));
    y.push_back(int32_t(exact::snap(o.y())));
  }
  min_x = *std::min_element(x.begin(), x.end());
  max_x = *std::max_element(x.begin(), x.end());
  min_y = *std::min_element(y.begin(), y.end());
  max_y = *std::max_element(y.begin(), y.end());
}

}  // namespace rst
