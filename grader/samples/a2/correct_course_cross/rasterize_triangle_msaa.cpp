#include <algorithm>
#include <cmath>

#include "a2.h"
#include "barycentric.h"
#include "rasterizer.h"

// A2T3 from the same loop: per pixel, per sample of pattern(), the sample's own inside test,
// depth test against sample_depth and colour by set_sample.
void rst::rasterizer::rasterize_triangle_msaa(const Triangle& t) {
  auto v = t.toVector4();
  float min_x = std::min(v[0].x(), std::min(v[1].x(), v[2].x()));
  float max_x = std::max(v[0].x(), std::max(v[1].x(), v[2].x()));
  float min_y = std::min(v[0].y(), std::min(v[1].y(), v[2].y()));
  float max_y = std::max(v[0].y(), std::max(v[1].y(), v[2].y()));
  if (!(min_x < width && min_y < height && max_x >= 0 && max_y >= 0)) return;

  int x_min = (int)std::max(0.0f, std::floor(min_x));
  int x_max = (int)std::min(width - 1.0f, std::ceil(max_x));
  int y_min = (int)std::max(0.0f, std::floor(min_y));
  int y_max = (int)std::min(height - 1.0f, std::ceil(max_y));

  const std::vector<Eigen::Vector2f>& offsets = pattern().offsets;
  for (int x = x_min; x <= x_max; x++) {
    for (int y = y_min; y <= y_max; y++) {
      for (int s = 0; s < (int)offsets.size(); s++) {
        float sx = x + offsets[s].x(), sy = y + offsets[s].y();
        if (!insideTriangle(sx, sy, t.v)) continue;
        auto [alpha, beta, gamma] = computeBarycentric2D(sx, sy, t.v);
        float z_interpolated = alpha * v[0].z() + beta * v[1].z() + gamma * v[2].z();
        if (z_interpolated < sample_depth(x, y, s)) {
          sample_depth(x, y, s) = z_interpolated;
          set_sample(x, y, s, t.getColor());
        }
      }
    }
  }
}
