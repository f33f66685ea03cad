#include <Eigen/Geometry>
#include <stdexcept>

#include "a1.h"

// A1T3, a correct submission written differently from the reference: Eigen's AngleAxis, which is
// Rodrigues' formula, on the normalised axis.
Eigen::Matrix4f get_rotation(Eigen::Vector3f axis, float angle) {
  const Eigen::Vector3d a = axis.cast<double>();
  if (!(a.squaredNorm() > 0.0)) throw std::invalid_argument("get_rotation: the zero axis has no direction");
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(double(angle) * EIGEN_PI / 180.0, a.normalized()).toRotationMatrix();
  return m.cast<float>();
}
