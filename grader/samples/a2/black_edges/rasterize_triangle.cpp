#include <algorithm>
#include <cmath>

#include "a2.h"
#include "rasterizer.h"

// A2T2, a correct submission written differently from the reference: columns in the outer loop,
// double precision, its own edge-function inside test and its own barycentric weights.
namespace {

struct edge_setup {
  double x0, y0, x1, y1, x2, y2, area;
  double w(int i, double px, double py) const {
    const double ax = i == 0 ? x1 : i == 1 ? x2 : x0, ay = i == 0 ? y1 : i == 1 ? y2 : y0;
    const double bx = i == 0 ? x2 : i == 1 ? x0 : x1, by = i == 0 ? y2 : i == 1 ? y0 : y1;
    return (bx - ax) * (py - ay) - (by - ay) * (px - ax);  // weight of the vertex opposite the edge
  }
};

}  // namespace

void rst::rasterizer::rasterize_triangle(const Triangle& t) {
  edge_setup e{t.v[0].x(), t.v[0].y(), t.v[1].x(), t.v[1].y(), t.v[2].x(), t.v[2].y(), 0};
  e.area = (e.x1 - e.x0) * (e.y2 - e.y0) - (e.x2 - e.x0) * (e.y1 - e.y0);
  if (e.area == 0 || std::isnan(e.area)) return;

  const double lo_x = std::min({e.x0, e.x1, e.x2}), hi_x = std::max({e.x0, e.x1, e.x2});
  const double lo_y = std::min({e.y0, e.y1, e.y2}), hi_y = std::max({e.y0, e.y1, e.y2});
  const int x_begin = int(std::max(0.0, std::floor(lo_x))), x_end = int(std::min(double(width), std::ceil(hi_x)));
  const int y_begin = int(std::max(0.0, std::floor(lo_y))), y_end = int(std::min(double(height), std::ceil(hi_y)));

  for (int x = x_begin; x < x_end; ++x)
    for (int y = y_begin; y < y_end; ++y) {
      const double px = x + 0.5, py = y + 0.5;
      const double w0 = e.w(0, px, py) / e.area, w1 = e.w(1, px, py) / e.area, w2 = e.w(2, px, py) / e.area;
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      if ((w0 == 0 || w1 == 0 || w2 == 0) && !insideTriangle(float(px), float(py), t.v)) continue;
      const double depth = w0 * t.v[0].z() + w1 * t.v[1].z() + w2 * t.v[2].z();
      const int i = get_index(x, y);
      if (depth < depth_buf[i]) {
        depth_buf[i] = float(depth);
        set_pixel(Eigen::Vector3f(float(x), float(y), float(depth)), t.getColor());
      }
    }
}
