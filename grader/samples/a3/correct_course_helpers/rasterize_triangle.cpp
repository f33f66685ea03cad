#include <algorithm>
#include <cmath>

#include "a2.h"
#include "a3.h"
#include "barycentric.h"
#include "perspective_interpolation.h"
#include "rasterizer.h"

// A3T1 from the course's loop: a floor/ceil bounding box clamped to the image, x outer,
// insideTriangle and computeBarycentric2D at the pixel centre, screen-space depth, and each
// attribute through the course API's rst::interpolate_perspective with the vertices' w.
void rst::rasterizer::rasterize_triangle(const Triangle& t, const std::array<Eigen::Vector3f, 3>& view_pos) {
  auto v = t.toVector4();
  float min_x = std::min({v[0].x(), v[1].x(), v[2].x()}), max_x = std::max({v[0].x(), v[1].x(), v[2].x()});
  float min_y = std::min({v[0].y(), v[1].y(), v[2].y()}), max_y = std::max({v[0].y(), v[1].y(), v[2].y()});
  if (!(max_x >= 0 && max_y >= 0 && min_x < width && min_y < height)) return;
  int x_min = (int)std::max(0.0f, std::floor(min_x)), x_max = (int)std::min(width - 1.0f, std::ceil(max_x));
  int y_min = (int)std::max(0.0f, std::floor(min_y)), y_max = (int)std::min(height - 1.0f, std::ceil(max_y));

  for (int x = x_min; x <= x_max; x++) {
    for (int y = y_min; y <= y_max; y++) {
      if (!insideTriangle(x + 0.5f, y + 0.5f, t.v)) continue;
      auto [alpha, beta, gamma] = computeBarycentric2D(x + 0.5f, y + 0.5f, t.v);
      float z_interpolated = alpha * v[0].z() + beta * v[1].z() + gamma * v[2].z();
      if (z_interpolated >= depth_buf[get_index(x, y)]) continue;
      depth_buf[get_index(x, y)] = z_interpolated;

      auto interpolated_color = rst::interpolate_perspective(alpha, beta, gamma, t.color[0], t.color[1], t.color[2], t.w);
      auto interpolated_normal = rst::interpolate_perspective(alpha, beta, gamma, t.normal[0], t.normal[1], t.normal[2], t.w);
      auto interpolated_texcoords =
          rst::interpolate_perspective(alpha, beta, gamma, t.tex_coords[0], t.tex_coords[1], t.tex_coords[2], t.w);
      auto interpolated_shadingcoords = rst::interpolate_perspective(alpha, beta, gamma, view_pos[0], view_pos[1], view_pos[2], t.w);

      fragment_shader_payload payload(interpolated_color, interpolated_normal.normalized(), interpolated_texcoords,
                                      texture ? &*texture : nullptr);
      payload.view_pos = interpolated_shadingcoords;
      auto pixel_color = fragment_shader(payload);
      set_pixel(Eigen::Vector3f(x, y, z_interpolated), pixel_color);
    }
  }
}
