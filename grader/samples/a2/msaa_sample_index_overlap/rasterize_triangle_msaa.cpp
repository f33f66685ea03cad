#include <algorithm>
#include <cmath>

#include "a2.h"
#include "barycentric.h"
#include "rasterizer.h"

// A2T3 with a depth and a colour per sample in the rasterizer's own per-sample buffers, indexed by
// the pixel's index plus the sample's.
void rst::rasterizer::rasterize_triangle_msaa(const Triangle& t) {
  const float min_x = std::min({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const float max_x = std::max({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const float min_y = std::min({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  const float max_y = std::max({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  const int x0 = std::max(0, int(std::floor(min_x))), x1 = std::min(width - 1, int(std::floor(max_x)));
  const int y0 = std::max(0, int(std::floor(min_y))), y1 = std::min(height - 1, int(std::floor(max_y)));
  for (int x = x0; x <= x1; ++x) {
    for (int y = y0; y <= y1; ++y) {
      for (int s = 0; s < pattern().count(); ++s) {
        const float sx = x + pattern().offsets[s].x(), sy = y + pattern().offsets[s].y();
        if (!insideTriangle(sx, sy, t.v)) continue;
        auto [alpha, beta, gamma] = computeBarycentric2D(sx, sy, t.v);
        const float z = alpha * t.v[0].z() + beta * t.v[1].z() + gamma * t.v[2].z();
        const int index = get_index(x, y) + s;
        if (z < sample_depth_buf[index]) {
          sample_depth_buf[index] = z;
          sample_color_buf[index] = t.getColor();
        }
      }
    }
  }
}
