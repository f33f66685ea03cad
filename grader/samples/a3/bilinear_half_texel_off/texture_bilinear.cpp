#include <algorithm>
#include <cmath>

#include "texture.h"

// A3T6 as many students write it (u_ratio, v_ratio, two horizontal lerps and one vertical), with
// the classic mistake "half a texel off": the position in texels is u * width, (1 - v) * height,
// without the - 0.5 that puts the texel centres at whole numbers.
Eigen::Vector3f Texture::getColorBilinear(float u, float v) const {
  if (std::isnan(u)) u = 0;
  if (std::isnan(v)) v = 0;
  u = std::clamp(u, 0.0f, 1.0f);
  v = std::clamp(v, 0.0f, 1.0f);
  float u_img = u * width;         // the mistake: no - 0.5
  float v_img = (1 - v) * height;  // the mistake: no - 0.5
  int u_min = int(std::floor(u_img)), v_min = int(std::floor(v_img));
  float u_ratio = u_img - u_min, v_ratio = v_img - v_min;
  Eigen::Vector3f top = (1 - u_ratio) * texel(u_min, v_min) + u_ratio * texel(u_min + 1, v_min);
  Eigen::Vector3f bottom = (1 - u_ratio) * texel(u_min, v_min + 1) + u_ratio * texel(u_min + 1, v_min + 1);
  return (1 - v_ratio) * top + v_ratio * bottom;
}
