#include <cmath>

#include "a0.h"

// A0T1 reference: T(tx, ty) * R(angle) applied to the homogeneous point as given.
Eigen::Vector3f rotate_then_translate(const Eigen::Vector3f& p, float angle, float tx, float ty) {
  const double a = angle * M_PI / 180.0;
  Eigen::Matrix3d r;
  // clang-format off
  r << std::cos(a), -std::sin(a), 0,
       std::sin(a), std::cos(a), 0,
       0, 0, 1;
  // clang-format on
  Eigen::Matrix3d t;
  // clang-format off
  t << 1, 0, tx,
       0, 1, ty,
       0, 0, 1;
  // clang-format on
  return (t * r * p.cast<double>()).cast<float>();
}
