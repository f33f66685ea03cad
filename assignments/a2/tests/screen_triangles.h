#pragma once

// Drawing triangles that are given directly in SCREEN space, through the rasterizer's public API.
//
// rasterize_triangle (A2T2) and rasterize_triangle_msaa (A2T3) are private members of
// rst::rasterizer: the only way in is draw(), which runs every vertex through
// model, view and projection, clips, divides by w and applies the viewport. These tests want to
// say "a triangle with its corners at these pixel positions and depths", and must not depend on
// your A1 matrices (A2 links your A1 files too, solved or not). So the model and view are the
// identity, and the projection below is written so that the whole vertex stage gives back exactly
// the (x, y, depth) it was handed:
//
//   For a vertex (x, y, d), the matrix gives the clip-space point
//       (1 - 2x / width,  1 - 2y / height,  2d - 1,  -1).
//   w = -1 is negative, which this kit reads as "in front of the camera" (the lecture's matrix
//   gives w = z_view, and the camera looks down -z). The near plane keeps every vertex with
//   d >= 0 (z - w = 2d >= 0), so nothing is clipped.
//   Dividing by w = -1 gives NDC (2x / width - 1, 2y / height - 1, 1 - 2d), and the viewport maps
//   that back to screen position (x, y) and depth (1 - z_ndc) / 2 = d.
//
// With power-of-two image sizes and coordinates with few binary digits (1.5, 6.25, ...) every step
// is exact in float arithmetic, so a vertex placed on a pixel centre stays on it.

#include <Eigen/Core>
#include <vector>

#include "rasterizer.h"

namespace a2_test {

// A triangle in screen space: v[i] = (x in pixels, y in pixels with +y up, depth in [0, 1]),
// one flat colour (RGB 0..255).
struct screen_triangle {
  Eigen::Vector3f v[3];
  Eigen::Vector3f color{255, 255, 255};
};

inline Eigen::Matrix4f screen_projection(int width, int height) {
  Eigen::Matrix4f p;
  // clang-format off
  p << -2.0f / width, 0, 0, 1,
       0, -2.0f / height, 0, 1,
       0, 0, 2, -1,
       0, 0, 0, -1;
  // clang-format on
  return p;
}

// Draws the triangles, in the order given, with one draw() call (Primitive::Triangle: the depth
// test is on; with a multi-sample pattern set, draw() uses rasterize_triangle_msaa and resolves).
inline void draw_screen_triangles(rst::rasterizer& r, const std::vector<screen_triangle>& triangles) {
  std::vector<Eigen::Vector3f> positions, colors;
  std::vector<Eigen::Vector3i> indices;
  for (const screen_triangle& t : triangles) {
    const int first = static_cast<int>(positions.size());
    for (int k = 0; k < 3; ++k) {
      positions.push_back(t.v[k]);
      colors.push_back(t.color);
    }
    indices.emplace_back(first, first + 1, first + 2);
  }
  r.set_model(Eigen::Matrix4f::Identity());
  r.set_view(Eigen::Matrix4f::Identity());
  r.set_projection(screen_projection(r.buffer_width(), r.buffer_height()));
  const auto pos = r.load_positions(positions);
  const auto ind = r.load_indices(indices);
  const auto col = r.load_colors(colors);
  r.draw(pos, ind, col, rst::Primitive::Triangle);
}

// The same triangle with its vertices in the opposite (clockwise <-> counter-clockwise) order.
inline screen_triangle reversed(screen_triangle t) {
  std::swap(t.v[1], t.v[2]);
  return t;
}

}  // namespace a2_test
