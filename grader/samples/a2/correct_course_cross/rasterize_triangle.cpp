#include <algorithm>
#include <cmath>

#include "a2.h"
#include "barycentric.h"
#include "rasterizer.h"

// A2T2 from the course skeleton's loop: toVector4, a floor/ceil bounding box (clamped to the
// image, which the kit's get_index needs), x outer and y inner, the pixel centre to
// insideTriangle and computeBarycentric2D, depth as the plain weighted sum.
void rst::rasterizer::rasterize_triangle(const Triangle& t) {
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

  for (int x = x_min; x <= x_max; x++) {
    for (int y = y_min; y <= y_max; y++) {
      if (!insideTriangle(x + 0.5f, y + 0.5f, t.v)) continue;
      auto [alpha, beta, gamma] = computeBarycentric2D(x + 0.5f, y + 0.5f, t.v);
      float z_interpolated = alpha * v[0].z() + beta * v[1].z() + gamma * v[2].z();
      int index = get_index(x, y);
      if (z_interpolated < depth_buf[index]) {
        depth_buf[index] = z_interpolated;
        set_pixel(Eigen::Vector3f(x, y, z_interpolated), t.getColor());
      }
    }
  }
}
