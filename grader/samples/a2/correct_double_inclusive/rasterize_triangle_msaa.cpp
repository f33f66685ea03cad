#include <algorithm>
#include <cmath>

#include "a2.h"
#include "barycentric.h"
#include "rasterizer.h"

// A2T3 by coverage first: per pixel, a bit mask of the samples of pattern() inside the triangle;
// a pixel with no covered sample is skipped, and each covered sample gets its own depth test
// (sample_depth) and colour (set_sample).
void rst::rasterizer::rasterize_triangle_msaa(const Triangle& t) {
  const int n = pattern().count();
  const double lo_x = std::min({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const double hi_x = std::max({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const double lo_y = std::min({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  const double hi_y = std::max({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  if (!(hi_x >= 0 && hi_y >= 0 && lo_x < width && lo_y < height)) return;
  const int x_begin = int(std::max(0.0, std::floor(lo_x))), x_end = int(std::min(width - 1.0, std::floor(hi_x)));
  const int y_begin = int(std::max(0.0, std::floor(lo_y))), y_end = int(std::min(height - 1.0, std::floor(hi_y)));
  const Eigen::Vector3f colour = t.getColor();

  for (int y = y_begin; y <= y_end; ++y)
    for (int x = x_begin; x <= x_end; ++x) {
      unsigned mask = 0;
      for (int s = 0; s < n; ++s)
        if (insideTriangle(x + pattern().offsets[s].x(), y + pattern().offsets[s].y(), t.v)) mask |= 1u << s;
      if (mask == 0) continue;
      for (int s = 0; s < n; ++s) {
        if (!(mask & (1u << s))) continue;
        const float sx = x + pattern().offsets[s].x(), sy = y + pattern().offsets[s].y();
        const auto [a, b, c] = computeBarycentric2D(sx, sy, t.v);
        const float z = a * t.v[0].z() + b * t.v[1].z() + c * t.v[2].z();
        float& stored = sample_depth(x, y, s);
        if (z < stored) {
          stored = z;
          set_sample(x, y, s, colour);
        }
      }
    }
}
