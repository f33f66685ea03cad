#include "a2.h"
#include "barycentric.h"
#include "exact_raster.h"
#include "rasterizer.h"

// A2T3 reference: the A2T2 coverage at every sample of the pattern, per-sample depth and colour.
void rst::rasterizer::rasterize_triangle_msaa(const Triangle& t) {
  const sample_pattern& p = pattern();
  const exact_samples samples(p);
  for_each_covered_sample(exact_triangle(t.v), samples, width, height, [&](int x, int y, int s) {
    const float sx = x + p.offsets[s].x(), sy = y + p.offsets[s].y();
    const auto [alpha, beta, gamma] = computeBarycentric2D(sx, sy, t.v);
    const float depth = alpha * t.v[0].z() + beta * t.v[1].z() + gamma * t.v[2].z();
    float& stored = sample_depth(x, y, s);
    if (depth < stored) {
      stored = depth;
      set_sample(x, y, s, t.getColor());
    }
  });
}
