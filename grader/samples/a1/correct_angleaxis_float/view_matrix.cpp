#include <Eigen/Geometry>
#include <stdexcept>

#include "a1.h"

// A1T4 with Eigen's geometry module in float: x = g x up, y = x x g, then an Affine3f made of the
// rotation (rows x, y, -g) and the translation by -eye.
Eigen::Matrix4f get_view_matrix(Eigen::Vector3f eye, Eigen::Vector3f gaze, Eigen::Vector3f up) {
  if (gaze.isZero(0)) throw std::invalid_argument("get_view_matrix: the gaze is zero");
  const Eigen::Vector3f g = gaze.normalized();
  const Eigen::Vector3f side = g.cross(up);
  if (up.isZero(0) || side.norm() <= 1e-6f * up.norm()) throw std::invalid_argument("get_view_matrix: up is parallel to the gaze");
  const Eigen::Vector3f x = side.normalized();
  const Eigen::Vector3f y = x.cross(g);
  Eigen::Matrix3f r;
  r.row(0) = x;
  r.row(1) = y;
  r.row(2) = -g;
  Eigen::Affine3f view = Eigen::Affine3f::Identity();
  view.linear() = r;
  view.translate(-eye);
  return view.matrix();
}
