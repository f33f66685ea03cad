#pragma once

#include <opencv2/core.hpp>

// Textures the project generates itself (no image files are shipped), as 8-bit images with
// row 0 at the top, ready for Texture(cv::Mat) or write_png. Texture coordinates as in
// docs/students/conventions.md: u to the right, v = 0 at the bottom row.
namespace rst {

// A checkerboard tinted by quadrant, so that a flipped or swapped coordinate is visible at once:
//   u < 1/2, v < 1/2 (bottom left) red      u >= 1/2, v < 1/2 (bottom right) green
//   u < 1/2, v >= 1/2 (top left)    blue     u >= 1/2, v >= 1/2 (top right)   yellow
// with a dark letter "F" in the middle of each quadrant, upright when v points up (a mirrored or
// upside-down F names the mistake) and a white border one cell wide along v = 0 (the bottom).
struct orientation_texture_params {
  int width = 512;
  int height = 512;
  int cells = 16;  // checker cells along each axis, even
};
cv::Mat make_orientation_texture(const orientation_texture_params& p);  // CV_8UC3, BGR

// A grey height map (0 = low, 255 = high) of smooth round bumps on a grid, for bump and
// displacement mapping: each bump's height falls from 255 at its centre to 0 at `radius` cells,
// as cos^2 (so its slope is continuous), on a background of 0.
struct height_map_params {
  int width = 512;
  int height = 512;
  int columns = 16;     // bumps along u
  int rows = 8;         // bumps along v
  float radius = 0.4f;  // of each bump, in cells (<= 0.5: bumps do not touch)
};
cv::Mat make_height_map(const height_map_params& p);  // CV_8UC1

}  // namespace rst
