#pragma once

// Test helpers: drawing triangles given directly in screen space through the rasterizer's public
// API, reading pixels back, and small ASCII rasters for failure messages.
//
// How a screen-space triangle reaches the rasterizer unchanged: the pipeline computes
// clip = projection * view * model * (x, y, z, 1), clips against the near plane (z - w >= 0),
// divides by w and applies the viewport. With identity model and view
// and projection = diag(-1, -1, -1, -1), a loaded position p becomes clip = (-p, -1): w = -1 is
// "in front of the camera" (this kit's w is the view-space z, negative in front; an identity
// projection would give w = +1, which the near plane rejects as behind the camera), the near
// plane becomes p.z <= 1, and the divide gives NDC = p. So we load NDC positions:
//   ndc.x = 2 * sx / width - 1,  ndc.y = 2 * sy / height - 1,  ndc.z = 1 - 2 * depth,
// the inverse of the viewport (framework/course/viewport.h). With power-of-two image sizes and screen
// coordinates that are multiples of 1/16 every step is exact in float, so a vertex put at
// x = 10.5 reaches rasterize_triangle at exactly 10.5 and fill-rule ties stay ties.
// (A public rasterizer::draw_screen_triangle(const Triangle&) would make this helper unnecessary.)

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "rasterizer.h"

namespace kit_test {

inline Eigen::Matrix4f screen_space_projection() { return Eigen::Vector4f(-1, -1, -1, -1).asDiagonal(); }

inline Eigen::Vector3f ndc_from_screen(const Eigen::Vector3f& s, int width, int height) {
  return {2.0f * s.x() / width - 1.0f, 2.0f * s.y() / height - 1.0f, 1.0f - 2.0f * s.z()};
}

// Draws the triangles (screen-space vertices: x, y in pixels with +y up, depth in [0, 1]) with
// one colour per vertex (RGB 0..255). Leaves model and view at identity and the projection at
// screen_space_projection().
inline void draw_screen(rst::rasterizer& r, const std::vector<Eigen::Vector3f>& screen_positions,
                        const std::vector<Eigen::Vector3i>& indices, const std::vector<Eigen::Vector3f>& colors,
                        rst::Primitive type = rst::Primitive::Triangle) {
  std::vector<Eigen::Vector3f> ndc;
  for (const auto& s : screen_positions) ndc.push_back(ndc_from_screen(s, r.buffer_width(), r.buffer_height()));
  r.set_model(Eigen::Matrix4f::Identity());
  r.set_view(Eigen::Matrix4f::Identity());
  r.set_projection(screen_space_projection());
  const auto pos = r.load_positions(ndc);
  const auto ind = r.load_indices(indices);
  const auto col = r.load_colors(colors);
  r.draw(pos, ind, col, type);
}

inline Eigen::Vector3f pixel(const rst::rasterizer& r, int x, int y) { return r.frame_buffer()[r.get_index(x, y)]; }

inline std::string str(const Eigen::Vector3f& c) {
  return "(" + std::to_string(c.x()) + ", " + std::to_string(c.y()) + ", " + std::to_string(c.z()) + ")";
}

// The image as text, top row first (as it is seen), one character per pixel from glyph(x, y).
inline std::string ascii(int width, int height, const std::function<char(int, int)>& glyph) {
  std::string out;
  for (int y = height - 1; y >= 0; --y) {
    for (int x = 0; x < width; ++x) out += glyph(x, y);
    out += '\n';
  }
  return out;
}

// '#' for a non-black pixel, '.' for black.
inline std::string ascii(const rst::rasterizer& r) {
  return ascii(r.buffer_width(), r.buffer_height(), [&](int x, int y) { return pixel(r, x, y).isZero() ? '.' : '#'; });
}

}  // namespace kit_test
