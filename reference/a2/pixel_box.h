#pragma once

#include <algorithm>
#include <cmath>

#include "triangle.h"

// Reference-only helper shared by A2T2 and A2T3: the pixels [x0, x1] x [y0, y1] whose samples can
// be inside the triangle, clamped to the image (empty when x0 > x1 or y0 > y1).
struct pixel_box {
  int x0, y0, x1, y1;
};

inline pixel_box bounding_box(const Triangle& t, int width, int height) {
  const float min_x = std::min({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const float max_x = std::max({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const float min_y = std::min({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  const float max_y = std::max({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  // Clamp in float before converting: a vertex can be far outside the image.
  auto to_pixel = [](float v, int size) { return int(std::clamp(std::floor(v), -1.0f, float(size))); };
  return {std::max(0, to_pixel(min_x, width)), std::max(0, to_pixel(min_y, height)),
          std::min(width - 1, to_pixel(max_x, width)), std::min(height - 1, to_pixel(max_y, height))};
}
