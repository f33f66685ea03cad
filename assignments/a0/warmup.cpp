#include "a0.h"

// A0T1: rotate_then_translate (the course's warm-up)
//
// Returns M p, where p = (x, y, w) is a point of the plane in homogeneous coordinates and
//
//   M = T(tx, ty) R(angle) = | 1  0  tx |   | cos a  -sin a  0 |
//                            | 0  1  ty | * | sin a   cos a  0 |
//                            | 0  0  1  |   |   0       0    1 |
//
// that is: first rotate p about the origin by `angle` DEGREES counter-clockwise, then translate
// it by (tx, ty). Build the two 3x3 matrices here (Eigen::Matrix3f, fill with <<) and multiply;
// do not call the A0T4 / A0T5 functions, so that this task stands on its own.
//
// Rules:
//   - angle is in degrees; std::cos and std::sin take radians (a = angle * pi / 180);
//   - the w component is used as given, not forced to 1: a point (w = 1) is rotated and
//     translated, a direction (w = 0) is only rotated, and the result's w equals p's w.
//
// Example (the course's warm-up): p = (2, 1, 1), angle = 45, (tx, ty) = (1, 2) gives
// (1.7071, 4.1213, 1).
Eigen::Vector3f rotate_then_translate(const Eigen::Vector3f& p, float angle, float tx, float ty) {
  // TODO A0T1: build R and T, return T * R * p.
  return p;
}
