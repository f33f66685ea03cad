#include <algorithm>
#include <cmath>

#include "a3.h"

// A3T4: bump_fragment_shader (bump mapping with a height map)
//
// bump_normal(payload): the normal payload.normal bent by the slope of the height map
// payload.texture (a3_shading::height(texture, u, v), (u, v) = payload.tex_coords), unit length:
//   n = normalize(payload.normal) (it arrives unit length from A3T1; normalising does no harm);
//   the tangent frame (README.md, "The TBN matrix"): T = normalize(y_axis x n) (along +u),
//     B = n x T (along +v), with y_axis = (0, 1, 0); where n is parallel to the y axis (|y x n|
//     below 1e-6) take T = (1, 0, 0);
//   TBN = the 3 x 3 matrix with columns T, B, n;
//   w, h = the texture's width and height;
//   dU = kh * kn * (height(u + 1 / w, v) - height(u, v));
//   dV = kh * kn * (height(u, v + 1 / h) - height(u, v));
//   ln = (-dU, -dV, 1);  result = normalize(TBN * ln).
// Without a texture it returns normalize(payload.normal).
//
// bump_fragment_shader(payload): the bent normal shown as a colour, exactly as
// normal_fragment_shader shows a normal: (n + 1) / 2 * 255.
Eigen::Vector3f bump_normal(const fragment_shader_payload& payload) {
  // TODO A3T4: the TBN matrix and the height map's slope. For now: the normal, unbent.
  return payload.normal.normalized();
}

Eigen::Vector3f bump_fragment_shader(const fragment_shader_payload& payload) {
  fragment_shader_payload bumped = payload;
  bumped.normal = bump_normal(payload);
  return normal_fragment_shader(bumped);
}
