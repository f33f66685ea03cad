#include "a1.h"

// A1T3 (bonus): get_rotation
//
// Returns the 4x4 matrix that rotates by `angle` DEGREES about `axis`, an axis through the origin,
// counter-clockwise when seen from the tip of the axis looking back at the origin. Use Rodrigues'
// rotation formula with the unit axis n = axis / |axis|:
//
//   R(n, a) = cos(a) I + (1 - cos(a)) n n^T + sin(a) N,   N = |  0   -nz   ny |
//                                                             |  nz   0   -nx |
//                                                             | -ny   nx   0  |
//
// Rules: the axis need not have length 1 (normalise it); a zero axis has no direction: throw
// std::invalid_argument saying so. get_rotation({0, 0, 1}, a) equals get_model_matrix(a).
Eigen::Matrix4f get_rotation(Eigen::Vector3f axis, float angle) {
  // TODO A1T3: Rodrigues' formula in the upper-left 3x3 block.
  return Eigen::Matrix4f::Identity();
}
