#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "a2.h"
#include "barycentric.h"
#include "rasterizer.h"

// A2T2 written the way the course's MSAA homework is: one loop for any number of samples per
// pixel, a depth and a colour per sample, and a resolve at the end that writes every pixel of the
// bounding box with the average of its samples (most of them keep the colour they already have).
namespace {

// The course's solution adds these to rst::rasterizer; here they live in the task file. Sample s
// of pixel (x, y) is at get_index(x, y) * n + s.
std::vector<Eigen::Vector3f> frame_sample;
std::vector<float> depth_sample;

}  // namespace

void rst::rasterizer::rasterize_triangle(const Triangle& t) {
  const int n = pattern().count();
  const size_t size = size_t(width) * height * n;
  // A new frame (the first triangle since clear()) starts the sample buffers over, as the course's
  // clear() does.
  if (counters().triangles_rasterized == 1 || frame_sample.size() != size) {
    frame_sample.assign(size, Eigen::Vector3f(0, 0, 0));
    depth_sample.assign(size, std::numeric_limits<float>::infinity());
  }

  auto v = t.toVector4();
  float min_x = std::min({v[0].x(), v[1].x(), v[2].x()});
  float max_x = std::max({v[0].x(), v[1].x(), v[2].x()});
  float min_y = std::min({v[0].y(), v[1].y(), v[2].y()});
  float max_y = std::max({v[0].y(), v[1].y(), v[2].y()});
  int x_min = std::max(0, (int)std::floor(min_x));
  int x_max = std::min(width - 1, (int)std::ceil(max_x));
  int y_min = std::max(0, (int)std::floor(min_y));
  int y_max = std::min(height - 1, (int)std::ceil(max_y));

  for (int x = x_min; x <= x_max; x++) {
    for (int y = y_min; y <= y_max; y++) {
      int index = get_index(x, y);
      for (int s = 0; s < n; s++) {
        float sx = x + pattern().offsets[s].x();
        float sy = y + pattern().offsets[s].y();
        if (!insideTriangle(sx, sy, t.v)) continue;
        auto [alpha, beta, gamma] = computeBarycentric2D(sx, sy, t.v);
        float z_interpolated = alpha * v[0].z() + beta * v[1].z() + gamma * v[2].z();
        if (z_interpolated < depth_sample[index * n + s]) {
          depth_sample[index * n + s] = z_interpolated;
          frame_sample[index * n + s] = t.getColor();
        }
      }
      // Resolve: the pixel is the average of its samples, its depth the nearest of them.
      Eigen::Vector3f color(0, 0, 0);
      float depth = std::numeric_limits<float>::infinity();
      for (int s = 0; s < n; s++) {
        color += frame_sample[index * n + s];
        depth = std::min(depth, depth_sample[index * n + s]);
      }
      depth_buf[index] = depth;
      set_pixel(Eigen::Vector3f(x, y, depth), color / n);
    }
  }
}
