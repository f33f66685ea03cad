#include <algorithm>
#include <cmath>

#include "a2.h"
#include "barycentric.h"
#include "rasterizer.h"

// A2T3 with a depth and a colour per sample, each covered sample given the triangle's colour
// times the covered fraction of its pixel, as the course's one-buffer MSAA does.
void rst::rasterizer::rasterize_triangle_msaa(const Triangle& t) {
  const float min_x = std::min({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const float max_x = std::max({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const float min_y = std::min({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  const float max_y = std::max({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  const int x0 = std::max(0, int(std::floor(min_x))), x1 = std::min(width - 1, int(std::floor(max_x)));
  const int y0 = std::max(0, int(std::floor(min_y))), y1 = std::min(height - 1, int(std::floor(max_y)));
  const int n = pattern().count();
  for (int x = x0; x <= x1; ++x) {
    for (int y = y0; y <= y1; ++y) {
      int count = 0;
      for (int s = 0; s < n; ++s)
        if (insideTriangle(x + pattern().offsets[s].x(), y + pattern().offsets[s].y(), t.v)) ++count;
      if (count == 0) continue;
      for (int s = 0; s < n; ++s) {
        const float sx = x + pattern().offsets[s].x(), sy = y + pattern().offsets[s].y();
        if (!insideTriangle(sx, sy, t.v)) continue;
        auto [alpha, beta, gamma] = computeBarycentric2D(sx, sy, t.v);
        const float z = alpha * t.v[0].z() + beta * t.v[1].z() + gamma * t.v[2].z();
        if (z < sample_depth(x, y, s)) {
          sample_depth(x, y, s) = z;
          set_sample(x, y, s, t.getColor() * count / float(n));
        }
      }
    }
  }
}
