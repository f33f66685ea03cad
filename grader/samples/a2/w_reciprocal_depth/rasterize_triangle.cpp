#include <algorithm>
#include <cmath>

#include "a2.h"
#include "barycentric.h"
#include "rasterizer.h"

// A2T2 as the course skeleton's hint writes the depth: the barycentric weights corrected by w.
void rst::rasterizer::rasterize_triangle(const Triangle& t) {
  const auto v = t.toVector4();
  const float min_x = std::min({v[0].x(), v[1].x(), v[2].x()}), max_x = std::max({v[0].x(), v[1].x(), v[2].x()});
  const float min_y = std::min({v[0].y(), v[1].y(), v[2].y()}), max_y = std::max({v[0].y(), v[1].y(), v[2].y()});
  const int x0 = std::max(0, int(std::floor(min_x))), x1 = std::min(width - 1, int(std::floor(max_x)));
  const int y0 = std::max(0, int(std::floor(min_y))), y1 = std::min(height - 1, int(std::floor(max_y)));
  for (int x = x0; x <= x1; ++x) {
    for (int y = y0; y <= y1; ++y) {
      if (!insideTriangle(x + 0.5f, y + 0.5f, t.v)) continue;
      auto [alpha, beta, gamma] = computeBarycentric2D(x + 0.5f, y + 0.5f, t.v);
      float w_reciprocal = 1.0f / (alpha / v[0].w() + beta / v[1].w() + gamma / v[2].w());
      float z_interpolated = alpha * v[0].z() / v[0].w() + beta * v[1].z() / v[1].w() + gamma * v[2].z() / v[2].w();
      z_interpolated *= w_reciprocal;
      if (z_interpolated < depth_buf[get_index(x, y)]) {
        depth_buf[get_index(x, y)] = z_interpolated;
        set_pixel(Eigen::Vector3f(x, y, z_interpolated), t.getColor());
      }
    }
  }
}
