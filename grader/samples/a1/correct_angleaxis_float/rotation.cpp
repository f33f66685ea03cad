#include <Eigen/Geometry>
#include <stdexcept>

#include "a1.h"

// A1T3 with Eigen's AngleAxisf in float on the normalised axis.
Eigen::Matrix4f get_rotation(Eigen::Vector3f axis, float angle) {
  if (axis.isZero(0)) throw std::invalid_argument("get_rotation: zero axis");
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) = Eigen::AngleAxisf(angle / 180.0f * float(EIGEN_PI), axis.normalized()).toRotationMatrix();
  return m;
}
