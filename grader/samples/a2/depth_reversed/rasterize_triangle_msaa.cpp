#include <algorithm>
#include <cmath>

#include "a2.h"
#include "barycentric.h"
#include "rasterizer.h"

// A2T3, a correct submission written differently from the reference: samples in the outer loop,
// rows inside, the box computed in double.
void rst::rasterizer::rasterize_triangle_msaa(const Triangle& t) {
  const double lo_x = std::min({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const double hi_x = std::max({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const double lo_y = std::min({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  const double hi_y = std::max({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  const int x0 = int(std::max(0.0, std::floor(lo_x))), x1 = int(std::min(double(width - 1), std::floor(hi_x)));
  const int y0 = int(std::max(0.0, std::floor(lo_y))), y1 = int(std::min(double(height - 1), std::floor(hi_y)));
  for (int s = 0; s < pattern().count(); ++s) {
    const Eigen::Vector2f offset = pattern().offsets[s];
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const float sx = x + offset.x(), sy = y + offset.y();
        if (!insideTriangle(sx, sy, t.v)) continue;
        const auto [a, b, c] = computeBarycentric2D(sx, sy, t.v);
        const double depth = double(a) * t.v[0].z() + double(b) * t.v[1].z() + double(c) * t.v[2].z();
        if (depth < sample_depth(x, y, s)) {
          sample_depth(x, y, s) = float(depth);
          set_sample(x, y, s, t.getColor());
        }
      }
  }
}
