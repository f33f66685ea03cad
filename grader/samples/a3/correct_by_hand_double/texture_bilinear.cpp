#include <algorithm>
#include <cmath>

#include "texture.h"

// A3T6 by weights in texel units: the position clamped to the centres' range (the same as
// clamping u, v to [0, 1] with texel()'s index clamp), the four texels weighed by the areas of
// the opposite sub-rectangles.
Eigen::Vector3f Texture::getColorBilinear(float u, float v) const {
  const float uu = u == u ? u : 0.0f, vv = v == v ? v : 0.0f;
  const float x = std::clamp(uu, 0.0f, 1.0f) * width - 0.5f;
  const float y = (1.0f - std::clamp(vv, 0.0f, 1.0f)) * height - 0.5f;
  const int i = int(std::floor(x)), j = int(std::floor(y));
  const float fx = x - i, fy = y - j;
  const float w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
  return w00 * texel(i, j) + w10 * texel(i + 1, j) + w01 * texel(i, j + 1) + w11 * texel(i + 1, j + 1);
}
