#include <stdexcept>

#include "a1.h"

// A1T4 reference: translate the eye to the origin, then rotate g to -z and t to +y. The rotation
// is the transpose of its inverse, whose columns are g x t, t and -g.
Eigen::Matrix4f get_view_matrix(Eigen::Vector3f eye, Eigen::Vector3f gaze, Eigen::Vector3f up) {
  const Eigen::Vector3d g0 = gaze.cast<double>();
  if (!g0.allFinite() || g0.norm() == 0.0) throw std::invalid_argument("get_view_matrix: the gaze is the zero vector");
  const Eigen::Vector3d g = g0.normalized();
  const Eigen::Vector3d up_perp = up.cast<double>() - up.cast<double>().dot(g) * g;
  if (!up_perp.allFinite() || up_perp.norm() <= 1e-9 * up.cast<double>().norm() || up.norm() == 0.0f)
    throw std::invalid_argument("get_view_matrix: the up vector is zero or parallel to the gaze");
  const Eigen::Vector3d t = up_perp.normalized();
  const Eigen::Vector3d e = g.cross(t);

  Eigen::Matrix4d inverse_rotation = Eigen::Matrix4d::Identity();
  inverse_rotation.block<3, 1>(0, 0) = e;
  inverse_rotation.block<3, 1>(0, 1) = t;
  inverse_rotation.block<3, 1>(0, 2) = -g;
  Eigen::Matrix4d translate = Eigen::Matrix4d::Identity();
  translate.block<3, 1>(0, 3) = -eye.cast<double>();
  return (inverse_rotation.transpose() * translate).cast<float>();
}
