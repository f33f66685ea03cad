#include <algorithm>
#include <cmath>

#include "a2.h"
#include "barycentric.h"
#include "rasterizer.h"

// A2T3 with the classic mistake "MSAA black edges": per-triangle blending. Each pixel counts the
// samples the triangle covers, tests ONE depth (at the centre) and writes the triangle's colour
// scaled by the covered fraction into every sample, so the background's black is mixed into
// every edge, also the edge two triangles share.
void rst::rasterizer::rasterize_triangle_msaa(const Triangle& t) {
  const float lo_x = std::min({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const float hi_x = std::max({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const float lo_y = std::min({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  const float hi_y = std::max({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  const int x0 = std::max(0, int(std::floor(lo_x))), x1 = std::min(width - 1, int(std::floor(hi_x)));
  const int y0 = std::max(0, int(std::floor(lo_y))), y1 = std::min(height - 1, int(std::floor(hi_y)));
  const int n = pattern().count();
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      int covered = 0;
      for (int s = 0; s < n; ++s)
        if (insideTriangle(x + pattern().offsets[s].x(), y + pattern().offsets[s].y(), t.v)) ++covered;
      if (covered == 0) continue;
      const auto [a, b, c] = computeBarycentric2D(x + 0.5f, y + 0.5f, t.v);
      const float depth = a * t.v[0].z() + b * t.v[1].z() + c * t.v[2].z();
      if (!(depth < sample_depth(x, y, 0))) continue;
      const Eigen::Vector3f colour = t.getColor() * (float(covered) / n);
      for (int s = 0; s < n; ++s) {
        sample_depth(x, y, s) = depth;
        set_sample(x, y, s, colour);
      }
    }
}
