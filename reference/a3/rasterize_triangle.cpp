#include <algorithm>
#include <cmath>

#include "a2.h"
#include "a3.h"
#include "barycentric.h"
#include "perspective_interpolation.h"
#include "rasterizer.h"

// A3T1 reference: the A2T2 loop (bounding box, inside test at pixel centres, screen-space depth,
// z-buffer), then the attributes with perspective-correct weights and the fragment shader.
void rst::rasterizer::rasterize_triangle(const Triangle& t, const std::array<Eigen::Vector3f, 3>& view_pos) {
  const Texture* tex = texture ? &*texture : nullptr;
  // The bounding box, clamped to the image (in float first: a vertex can be far outside it).
  const float min_x = std::min({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const float max_x = std::max({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const float min_y = std::min({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  const float max_y = std::max({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  if (!(max_x >= 0 && max_y >= 0 && min_x < width && min_y < height)) return;  // also NaN
  const int x0 = int(std::clamp(std::floor(min_x), 0.0f, float(width - 1)));
  const int x1 = int(std::clamp(std::floor(max_x), 0.0f, float(width - 1)));
  const int y0 = int(std::clamp(std::floor(min_y), 0.0f, float(height - 1)));
  const int y1 = int(std::clamp(std::floor(max_y), 0.0f, float(height - 1)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const float px = x + 0.5f, py = y + 0.5f;
      if (!insideTriangle(px, py, t.v)) continue;
      const auto [alpha, beta, gamma] = computeBarycentric2D(px, py, t.v);
      const float depth = alpha * t.v[0].z() + beta * t.v[1].z() + gamma * t.v[2].z();
      float& stored = depth_buf[get_index(x, y)];
      if (!(depth < stored)) continue;
      stored = depth;
      const auto [a, b, c] = rst::perspective_weights(alpha, beta, gamma, t.w);
      fragment_shader_payload payload(a * t.color[0] + b * t.color[1] + c * t.color[2],
                                      (a * t.normal[0] + b * t.normal[1] + c * t.normal[2]).normalized(),
                                      a * t.tex_coords[0] + b * t.tex_coords[1] + c * t.tex_coords[2], tex);
      payload.view_pos = a * view_pos[0] + b * view_pos[1] + c * view_pos[2];
      set_pixel(Eigen::Vector3f(float(x), float(y), depth), fragment_shader(payload));
    }
  }
}
