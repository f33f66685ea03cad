#include <algorithm>
#include <cmath>
#include <limits>

#include "a2.h"
#include "barycentric.h"
#include "rasterizer.h"

// A2T3 written the way the course's MSAA homework is: a depth and a colour per sample, then a
// resolve that writes every pixel of the bounding box with the average of its samples, covered
// or not (the framework resolves again after draw(), to the same colours).
void rst::rasterizer::rasterize_triangle_msaa(const Triangle& t) {
  auto v = t.toVector4();
  float min_x = std::min({v[0].x(), v[1].x(), v[2].x()});
  float max_x = std::max({v[0].x(), v[1].x(), v[2].x()});
  float min_y = std::min({v[0].y(), v[1].y(), v[2].y()});
  float max_y = std::max({v[0].y(), v[1].y(), v[2].y()});
  int x_min = std::max(0, (int)std::floor(min_x));
  int x_max = std::min(width - 1, (int)std::ceil(max_x));
  int y_min = std::max(0, (int)std::floor(min_y));
  int y_max = std::min(height - 1, (int)std::ceil(max_y));
  const int n = pattern().count();

  for (int x = x_min; x <= x_max; x++) {
    for (int y = y_min; y <= y_max; y++) {
      for (int s = 0; s < n; s++) {
        float sx = x + pattern().offsets[s].x();
        float sy = y + pattern().offsets[s].y();
        if (!insideTriangle(sx, sy, t.v)) continue;
        auto [alpha, beta, gamma] = computeBarycentric2D(sx, sy, t.v);
        float z_interpolated = alpha * v[0].z() + beta * v[1].z() + gamma * v[2].z();
        if (z_interpolated < sample_depth(x, y, s)) {
          sample_depth(x, y, s) = z_interpolated;
          set_sample(x, y, s, t.getColor());
        }
      }
      Eigen::Vector3f color(0, 0, 0);
      for (int s = 0; s < n; s++) color += sample_color_buf[get_sample_index(x, y, s)];
      set_pixel(Eigen::Vector3f(x, y, 1), color / n);
    }
  }
}
