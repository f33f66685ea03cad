#include <algorithm>
#include <cmath>

#include "texture.h"

// A3T6 by lerps, vertical first: the two columns i0 and i0 + 1 are each blended between rows j0
// and j0 + 1, then the two results across. texel() clamps the indices at the borders.
Eigen::Vector3f Texture::getColorBilinear(float u, float v) const {
  if (std::isnan(u)) u = 0;
  if (std::isnan(v)) v = 0;
  u = std::clamp(u, 0.0f, 1.0f);
  v = std::clamp(v, 0.0f, 1.0f);
  float x = u * width - 0.5f;
  float y = (1.0f - v) * height - 0.5f;
  int i0 = (int)std::floor(x), j0 = (int)std::floor(y);
  float s = x - i0, t = y - j0;
  auto lerp = [](float a, Eigen::Vector3f c0, Eigen::Vector3f c1) { return (1 - a) * c0 + a * c1; };
  Eigen::Vector3f left = lerp(t, texel(i0, j0), texel(i0, j0 + 1));
  Eigen::Vector3f right = lerp(t, texel(i0 + 1, j0), texel(i0 + 1, j0 + 1));
  return lerp(s, left, right);
}
