#include "a2.h"
#include "barycentric.h"
#include "exact_raster.h"
#include "rasterizer.h"

// A2T2 reference: coverage from the exact core (framework/exact_raster.h: snapped to 1/256 pixel,
// top-left rule) at pixel centres, screen-space depth, z-buffer.
void rst::rasterizer::rasterize_triangle(const Triangle& t) {
  for_each_covered_pixel(exact_triangle(t.v), width, height, [&](int x, int y) {
    const float px = x + 0.5f, py = y + 0.5f;
    const auto [alpha, beta, gamma] = computeBarycentric2D(px, py, t.v);
    const float depth = alpha * t.v[0].z() + beta * t.v[1].z() + gamma * t.v[2].z();
    float& stored = depth_buf[get_index(x, y)];
    if (depth < stored) {
      stored = depth;
      set_pixel(Eigen::Vector3f(float(x), float(y), depth), t.getColor());
    }
  });
}
