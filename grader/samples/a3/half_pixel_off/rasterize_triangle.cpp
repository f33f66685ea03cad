#include <algorithm>
#include <cmath>
#include <tuple>

#include "a2.h"
#include "a3.h"
#include "barycentric.h"
#include "rasterizer.h"

// A3T1 written from the course skeleton's A2 loop (insideTriangle(x, y, t.v) with the int pixel,
// computeBarycentric2D(x, y, t.v)), with the classic mistake "sampling at the pixel corner": the
// inside test and the barycentric coordinates take (x, y), not the pixel centre (x + 0.5, y + 0.5).
// The attributes are interpolated perspective-correctly.
void rst::rasterizer::rasterize_triangle(const Triangle& t, const std::array<Eigen::Vector3f, 3>& view_pos) {
  auto v = t.v;
  float min_x = std::min({v[0].x(), v[1].x(), v[2].x()}), max_x = std::max({v[0].x(), v[1].x(), v[2].x()});
  float min_y = std::min({v[0].y(), v[1].y(), v[2].y()}), max_y = std::max({v[0].y(), v[1].y(), v[2].y()});
  int x_min = std::max(0, int(std::floor(min_x))), x_max = std::min(width - 1, int(std::ceil(max_x)));
  int y_min = std::max(0, int(std::floor(min_y))), y_max = std::min(height - 1, int(std::ceil(max_y)));
  for (int x = x_min; x <= x_max; x++) {
    for (int y = y_min; y <= y_max; y++) {
      if (!insideTriangle(float(x), float(y), t.v)) continue;  // the mistake: the corner
      auto [alpha, beta, gamma] = computeBarycentric2D(float(x), float(y), t.v);
      float z_interpolated = alpha * v[0].z() + beta * v[1].z() + gamma * v[2].z();
      if (z_interpolated >= depth_buf[get_index(x, y)]) continue;
      depth_buf[get_index(x, y)] = z_interpolated;
      float a = alpha / t.w[0], b = beta / t.w[1], c = gamma / t.w[2];
      float sum = a + b + c;
      a /= sum;
      b /= sum;
      c /= sum;
      auto interpolated_color = a * t.color[0] + b * t.color[1] + c * t.color[2];
      auto interpolated_normal = (a * t.normal[0] + b * t.normal[1] + c * t.normal[2]).normalized();
      auto interpolated_texcoords = a * t.tex_coords[0] + b * t.tex_coords[1] + c * t.tex_coords[2];
      auto interpolated_shadingcoords = a * view_pos[0] + b * view_pos[1] + c * view_pos[2];
      fragment_shader_payload payload(interpolated_color, interpolated_normal, interpolated_texcoords,
                                      texture ? &*texture : nullptr);
      payload.view_pos = interpolated_shadingcoords;
      set_pixel(Eigen::Vector3f(float(x), float(y), z_interpolated), fragment_shader(payload));
    }
  }
}
