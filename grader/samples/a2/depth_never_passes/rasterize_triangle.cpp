#include <algorithm>
#include <cmath>

#include "a2.h"
#include "barycentric.h"
#include "rasterizer.h"

// A2T2 written from the course's skeleton (its bounding box, insideTriangle at the pixel centre,
// computeBarycentric2D), with the classic mistake "depth comparison flipped": `z > depth_buf`.
// The depth buffer starts at +infinity, so no fragment ever passes and nothing is drawn.
void rst::rasterizer::rasterize_triangle(const Triangle& t) {
  const auto v = t.toVector4();
  float min_x = std::min({v[0].x(), v[1].x(), v[2].x()}), max_x = std::max({v[0].x(), v[1].x(), v[2].x()});
  float min_y = std::min({v[0].y(), v[1].y(), v[2].y()}), max_y = std::max({v[0].y(), v[1].y(), v[2].y()});
  int x0 = std::max(0, int(std::floor(min_x))), x1 = std::min(width - 1, int(std::ceil(max_x)));
  int y0 = std::max(0, int(std::floor(min_y))), y1 = std::min(height - 1, int(std::ceil(max_y)));
  for (int x = x0; x <= x1; x++) {
    for (int y = y0; y <= y1; y++) {
      if (!insideTriangle(x + 0.5f, y + 0.5f, t.v)) continue;
      auto [alpha, beta, gamma] = computeBarycentric2D(x + 0.5f, y + 0.5f, t.v);
      float z_interpolated = alpha * v[0].z() + beta * v[1].z() + gamma * v[2].z();
      int index = get_index(x, y);
      if (z_interpolated > depth_buf[index]) {
        depth_buf[index] = z_interpolated;
        set_pixel(Eigen::Vector3f(x, y, z_interpolated), t.getColor());
      }
    }
  }
}
