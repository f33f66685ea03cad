#include <cmath>
#include <stdexcept>

#include "a1.h"

// A1T3: Rodrigues' formula with 4x4 matrices, as many course solutions write it: the axis as a
// direction (w = 0), cos I + (1 - cos) n n^T + sin N in 4x4, then the corner set back to 1.
Eigen::Matrix4f get_rotation(Eigen::Vector3f axis, float angle) {
  const double length = axis.cast<double>().norm();
  if (!(length > 0)) throw std::invalid_argument("get_rotation: the axis (0, 0, 0) has no direction");
  const Eigen::Vector4d n(axis.x() / length, axis.y() / length, axis.z() / length, 0);
  const double a = angle * M_PI / 180.0;
  Eigen::Matrix4d N;
  N << 0, -n.z(), n.y(), 0,
       n.z(), 0, -n.x(), 0,
       -n.y(), n.x(), 0, 0,
       0, 0, 0, 0;
  Eigen::Matrix4d r = std::cos(a) * Eigen::Matrix4d::Identity() + (1 - std::cos(a)) * n * n.transpose() + std::sin(a) * N;
  r(3, 3) = 1;
  return r.cast<float>();
}
