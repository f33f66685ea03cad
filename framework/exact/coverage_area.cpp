#include "coverage_area.h"

namespace rst {

namespace {
struct point {
  double x, y;
};
}  // namespace

double unit_square_area_inside(const half_plane* planes, int count) {
  // A convex polygon clipped by a line gains at most one vertex: 4 + count.
  point poly[16] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, out[16];
  int n = 4;
  for (int k = 0; k < count && n > 0; ++k) {
    const half_plane& h = planes[k];
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const point& p = poly[i];
      const point& q = poly[(i + 1) % n];
      const double ep = h.a * p.x + h.b * p.y + h.c, eq = h.a * q.x + h.b * q.y + h.c;
      if (ep >= 0) out[m++] = p;
      if ((ep >= 0) != (eq >= 0)) {
        const double t = ep / (ep - eq);
        out[m++] = {p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)};
      }
    }
    n = m;
    std::copy(out, out + m, poly);
  }
  double twice_area = 0;
  for (int i = 0; i < n; ++i) {
    const point& p = poly[i];
    const point& q = poly[(i + 1) % n];
    twice_area += p.x * q.y - q.x * p.y;
  }
  return std::clamp(twice_area / 2, 0.0, 1.0);
}

double pixel_coverage(const snapped_triangle& t, int x, int y) {
  // Vertices relative to the pixel's corner, in pixels: exact in double (grid units / 256).
  double vx[3], vy[3];
  for (int k = 0; k < 3; ++k) {
    vx[k] = double(t.x[k] - int64_t(x) * exact::unit) / double(exact::unit);
    vy[k] = double(t.y[k] - int64_t(y) * exact::unit) / double(exact::unit);
  }
  // Counter-clockwise: the inside is to the left of each edge (a, b), where
  // (b - a) x (p - a) = -(by - ay) * px + (bx - ax) * py + (by - ay) * ax - (bx - ax) * ay >= 0.
  half_plane h[3];
  for (int k = 0; k < 3; ++k) {
    const int j = (k + 1) % 3;
    const double dx = vx[j] - vx[k], dy = vy[j] - vy[k];
    h[k] = {-dy, dx, dy * vx[k] - dx * vy[k]};
  }
  return unit_square_area_inside(h, 3);
}

std::vector<double> coverage_image(const std::vector<exact_triangle>& triangles, int width, int height) {
  std::vector<double> image(size_t(width) * size_t(height), 0.0);
  for (const exact_triangle& t : triangles)
    for_each_pixel_area(t, width, height, [&](int x, int y, double area) { image[size_t(y) * width + x] += area; });
  return image;
}

}  // namespace rst
