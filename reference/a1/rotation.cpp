#include <cmath>
#include <stdexcept>

#include "a1.h"

// A1T3 reference: Rodrigues' rotation formula about the normalised axis.
Eigen::Matrix4f get_rotation(Eigen::Vector3f axis, float angle) {
  const Eigen::Vector3d a = axis.cast<double>();
  if (!a.allFinite() || a.norm() == 0.0)
    throw std::invalid_argument("get_rotation: the axis is the zero vector (or not finite), so it has no direction");
  const Eigen::Vector3d n = a.normalized();
  const double theta = angle * M_PI / 180.0;
  Eigen::Matrix3d cross;
  cross << 0, -n.z(), n.y(),
           n.z(), 0, -n.x(),
           -n.y(), n.x(), 0;
  const Eigen::Matrix3d r =
      std::cos(theta) * Eigen::Matrix3d::Identity() + (1 - std::cos(theta)) * n * n.transpose() + std::sin(theta) * cross;
  Eigen::Matrix4f out = Eigen::Matrix4f::Identity();
  out.block<3, 3>(0, 0) = r.cast<float>();
  return out;
}
