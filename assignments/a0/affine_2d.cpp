#include "a0.h"

// A0T5: translation and rotation about a point (lecture 3).
//
// A translation is not linear (it moves the origin), so it has no 2x2 matrix; homogeneous
// coordinates give it a 3x3 one. Points have w = 1 and are moved; directions (w = 0) are not.
//
//   T(tx, ty) = | 1  0  tx |     T (x, y, 1) = (x + tx, y + ty, 1),   T (x, y, 0) = (x, y, 0).
//               | 0  1  ty |
//               | 0  0  1  |

// Returns T(tx, ty).
Eigen::Matrix3f translate_2d(float tx, float ty) {
  // TODO A0T5: the translation matrix.
  return Eigen::Matrix3f::Identity();
}

// Returns the rotation by `angle` DEGREES counter-clockwise about the point c:
//
//   T(c) R(angle) T(-c)
//
// read right to left: move c to the origin, rotate about the origin, move the origin back to c.
// The point c itself stays where it is. Build it from translate_2d (A0T5) and rotate_2d (A0T4).
// Matrices act right to left on a column vector: in M2 * M1 * p, M1 happens first.
Eigen::Matrix3f rotate_about_2d(const Eigen::Vector2f& c, float angle) {
  // TODO A0T5: compose the three matrices in the right order.
  return Eigen::Matrix3f::Identity();
}
