#pragma once

#include <Eigen/Core>
#include <functional>

namespace rst {

// Clips the segment a-b (screen space, pixels) to the rectangle [0, width] x [0, height]
// (Liang-Barsky). Returns false when nothing of it is inside; otherwise updates a and b.
bool clip_segment(Eigen::Vector2f& a, Eigen::Vector2f& b, int width, int height);

// Bresenham's line between the pixels that contain a and b, both ends included, after clipping to
// the image, so it never visits a pixel outside [0, width) x [0, height). plot(x, y) per pixel.
void draw_line(Eigen::Vector2f a, Eigen::Vector2f b, int width, int height,
               const std::function<void(int, int)>& plot);

}  // namespace rst
