#include "a2.h"
#include "barycentric.h"
#include "pixel_box.h"
#include "rasterizer.h"

// A2T2 reference: bounding box, inside test at pixel centres, screen-space depth, z-buffer.
void rst::rasterizer::rasterize_triangle(const Triangle& t) {
  const pixel_box box = bounding_box(t, width, height);
  for (int y = box.y0; y <= box.y1; ++y)
    for (int x = box.x0; x <= box.x1; ++x) {
      const float px = x + 0.5f, py = y + 0.5f;
      if (!insideTriangle(px, py, t.v)) continue;
      const auto [alpha, beta, gamma] = computeBarycentric2D(px, py, t.v);
      const float depth = alpha * t.v[0].z() + beta * t.v[1].z() + gamma * t.v[2].z();
      float& stored = depth_buf[get_index(x, y)];
      if (depth < stored) {
        stored = depth;
        set_pixel(Eigen::Vector3f(float(x), float(y), depth), t.getColor());
      }
    }
}
