#include <cmath>
#include <stdexcept>

#include "a1.h"

// A1T3: Rodrigues' formula written out by hand in float, on the normalised axis.
Eigen::Matrix4f get_rotation(Eigen::Vector3f axis, float angle) {
  if (axis.norm() == 0.0f) throw std::invalid_argument("get_rotation: a zero axis has no direction");
  const Eigen::Vector3f k = axis / axis.norm();
  const float a = angle / 180.0f * 3.1415926f;
  Eigen::Matrix3f N;
  N << 0, -k.z(), k.y(),
       k.z(), 0, -k.x(),
       -k.y(), k.x(), 0;
  const Eigen::Matrix3f R = std::cos(a) * Eigen::Matrix3f::Identity() + (1 - std::cos(a)) * k * k.transpose() + std::sin(a) * N;
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = R(i, j);
  return m;
}
