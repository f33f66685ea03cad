#include <stdexcept>

#include "a1.h"

// A1T4, a correct submission written differently from the reference: the rows of R_view are
// g x t, t and -g, and the translation is folded in as -R_view * eye.
Eigen::Matrix4f get_view_matrix(Eigen::Vector3f eye, Eigen::Vector3f gaze, Eigen::Vector3f up) {
  const Eigen::Vector3d g = gaze.cast<double>().normalized();
  const Eigen::Vector3d up_perp = up.cast<double>() - up.cast<double>().dot(g) * g;
  // Eigen's normalized() returns a zero vector unchanged: test the lengths (NaN fails them too).
  if (!(g.norm() > 0) || !(up_perp.norm() > 1e-9 * up.cast<double>().norm()))
    throw std::invalid_argument("get_view_matrix: degenerate gaze or up");
  const Eigen::Vector3d t = up_perp.normalized();
  Eigen::Matrix3d r;
  r.row(0) = g.cross(t);
  r.row(1) = t;
  r.row(2) = -g;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = r;
  m.topRightCorner<3, 1>() = -r * eye.cast<double>();
  return m.cast<float>();
}
