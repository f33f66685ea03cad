#include <stdexcept>

#include "a1.h"

// A1T4 in double: Gram-Schmidt on up, then R_view^-1 with columns e, t, -g, transposed.
Eigen::Matrix4f get_view_matrix(Eigen::Vector3f eye, Eigen::Vector3f gaze, Eigen::Vector3f up) {
  const Eigen::Vector3d g0 = gaze.cast<double>(), u0 = up.cast<double>();
  if (g0.squaredNorm() == 0) throw std::invalid_argument("get_view_matrix: zero gaze");
  const Eigen::Vector3d g = g0 / g0.norm();
  const Eigen::Vector3d perp = u0 - g * g.dot(u0);
  if (u0.squaredNorm() == 0 || perp.norm() <= 1e-9 * u0.norm())
    throw std::invalid_argument("get_view_matrix: up is zero or along the gaze");
  const Eigen::Vector3d t = perp / perp.norm();
  Eigen::Matrix3d inverse;
  inverse.col(0) = g.cross(t);
  inverse.col(1) = t;
  inverse.col(2) = -g;
  const Eigen::Matrix3d rotation = inverse.transpose();
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<3, 3>(0, 0) = rotation;
  view.block<3, 1>(0, 3) = -(rotation * eye.cast<double>());
  return view.cast<float>();
}
