#include "a2.h"
#include "barycentric.h"
#include "pixel_box.h"
#include "rasterizer.h"

// A2T3 reference: the A2T2 loop at every sample of the pattern, per-sample depth and colour.
void rst::rasterizer::rasterize_triangle_msaa(const Triangle& t) {
  const pixel_box box = bounding_box(t, width, height);
  const sample_pattern& p = pattern();
  for (int y = box.y0; y <= box.y1; ++y)
    for (int x = box.x0; x <= box.x1; ++x)
      for (int s = 0; s < p.count(); ++s) {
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
