#include <algorithm>
#include <cmath>

#include "a2.h"
#include "barycentric.h"
#include "rasterizer.h"

// A2T3 reference: the A2T2 loop with the inside test and the depth test at every sample of the
// pattern (sample_depth, set_sample), as the handout asks.
void rst::rasterizer::rasterize_triangle_msaa(const Triangle& t) {
  const sample_pattern& p = pattern();
  // The bounding box, clamped to the image (in float first: a vertex can be far outside it).
  const float min_x = std::min({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const float max_x = std::max({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const float min_y = std::min({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  const float max_y = std::max({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  if (!(max_x >= 0 && max_y >= 0 && min_x < width && min_y < height)) return;  // also NaN
  const int x0 = int(std::clamp(std::floor(min_x), 0.0f, float(width - 1)));
  const int x1 = int(std::clamp(std::floor(max_x), 0.0f, float(width - 1)));
  const int y0 = int(std::clamp(std::floor(min_y), 0.0f, float(height - 1)));
  const int y1 = int(std::clamp(std::floor(max_y), 0.0f, float(height - 1)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      for (int s = 0; s < int(p.offsets.size()); ++s) {
        const float sx = x + p.offsets[s].x(), sy = y + p.offsets[s].y();
        if (!insideTriangle(sx, sy, t.v)) continue;
        const auto [alpha, beta, gamma] = computeBarycentric2D(sx, sy, t.v);
        const float depth = alpha * t.v[0].z() + beta * t.v[1].z() + gamma * t.v[2].z();
        float& stored = sample_depth(x, y, s);
        if (depth < stored) {
          stored = depth;
          set_sample(x, y, s, t.getColor());
        }
      }
    }
  }
}
