#pragma once

// The classic bilinear-filtering mistakes (docs/instructors/grader.md), as the A3 driver computes
// them for the grader's mistake models: the handout's getColorBilinear (assignments/a3/README.md,
// A3T6) with one step done wrong. Only the reference driver runs them, on a model's input. (A
// texture read upside down, v not flipped, needs no code of its own: it is the right lookup at
// 1 - v.)
//   "bilinear_weights_swapped": each lerp weighs the far texel by what belongs to the near one,
//                               lerp(1 - s, ...) and lerp(1 - t, ...);
//   "bilinear_half_texel_off":  x = u * width, y = (1 - v) * height, without the - 0.5 that puts
//                               texel centres at whole numbers.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>

#include "driver_io.h"
#include "texture.h"

namespace driver {

inline Eigen::Vector3f bilinear_mistake(const Texture& texture, float u, float v, const std::string& mistake) {
  const bool swapped = mistake == "bilinear_weights_swapped", half = mistake == "bilinear_half_texel_off";
  if (!swapped && !half) throw input_error("no bilinear mistake \"" + mistake + "\"");
  const float cu = std::isnan(u) ? 0.0f : std::clamp(u, 0.0f, 1.0f);
  const float cv = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
  const float offset = half ? 0.0f : 0.5f;
  const float x = cu * texture.width - offset, y = (1 - cv) * texture.height - offset;
  const int i0 = int(std::floor(x)), j0 = int(std::floor(y));
  const float s = swapped ? 1 - (x - i0) : x - i0, t = swapped ? 1 - (y - j0) : y - j0;
  auto lerp = [](float a, const Eigen::Vector3f& c0, const Eigen::Vector3f& c1) { return c0 + a * (c1 - c0); };
  return lerp(t, lerp(s, texture.texel(i0, j0), texture.texel(i0 + 1, j0)),
              lerp(s, texture.texel(i0, j0 + 1), texture.texel(i0 + 1, j0 + 1)));
}

}  // namespace driver
