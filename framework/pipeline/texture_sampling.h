#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "scene.h"
#include "texture.h"

// The scene pipeline's texture lookups (docs/students/conventions.md, "Texture coordinates"): nearest is
// the course's Texture::getColor; bilinear weighs the four texels around (u, v), with texel
// centres at ((i + 0.5) / width, 1 - (j + 0.5) / height) and clamp-to-edge (Texture::texel clamps
// its indices). Coordinates that are NaN read as 0, as getColor does.
namespace rst {

inline Eigen::Vector3f sample_bilinear(const Texture& t, float u, float v) {
  if (std::isnan(u)) u = 0;
  if (std::isnan(v)) v = 0;
  const float x = std::clamp(u, 0.0f, 1.0f) * float(t.width) - 0.5f;
  const float y = (1.0f - std::clamp(v, 0.0f, 1.0f)) * float(t.height) - 0.5f;
  const float x0 = std::floor(x), y0 = std::floor(y);
  const float s = x - x0, r = y - y0;
  const int i = int(x0), j = int(y0);
  const Eigen::Vector3f top = (1 - s) * t.texel(i, j) + s * t.texel(i + 1, j);
  const Eigen::Vector3f bottom = (1 - s) * t.texel(i, j + 1) + s * t.texel(i + 1, j + 1);
  return (1 - r) * top + r * bottom;
}

template <texture_filter Filter>
Eigen::Vector3f sample_texture(const Texture& t, float u, float v) {
  static_assert(Filter == texture_filter::nearest || Filter == texture_filter::bilinear,
                "nearest or bilinear: trilinear needs the footprint (mipmap.h)");
  if constexpr (Filter == texture_filter::nearest)
    return t.getColor(u, v);
  else
    return sample_bilinear(t, u, v);
}

}  // namespace rst
