#include <cmath>
#include <stdexcept>

#include "a1.h"

// A1T3 with Rodrigues' formula written out from the lecture, R = cos a I + (1 - cos a) n n^T + sin a N,
// on the axis as it is passed in.
Eigen::Matrix4f get_rotation(Eigen::Vector3f axis, float angle) {
  if (axis.x() == 0 && axis.y() == 0 && axis.z() == 0) throw std::invalid_argument("get_rotation: zero axis");
  const float a = angle / 180.0f * float(M_PI);
  Eigen::Matrix3f N;
  N << 0, -axis.z(), axis.y(),
       axis.z(), 0, -axis.x(),
       -axis.y(), axis.x(), 0;
  const Eigen::Matrix3f R =
      std::cos(a) * Eigen::Matrix3f::Identity() + (1 - std::cos(a)) * axis * axis.transpose() + std::sin(a) * N;
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  model.block<3, 3>(0, 0) = R;
  return model;
}
