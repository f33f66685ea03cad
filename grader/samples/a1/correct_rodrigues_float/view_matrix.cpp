#include <stdexcept>

#include "a1.h"

// A1T4 in float: the unit vectors g, t and e = g x t, R_view with them as rows, T_view apart.
Eigen::Matrix4f get_view_matrix(Eigen::Vector3f eye, Eigen::Vector3f gaze, Eigen::Vector3f up) {
  if (gaze.norm() == 0.0f) throw std::invalid_argument("get_view_matrix: the gaze is zero");
  const Eigen::Vector3f g = gaze.normalized();
  const Eigen::Vector3f t_raw = up - up.dot(g) * g;
  if (t_raw.norm() < 1e-6f * up.norm() || up.norm() == 0.0f)
    throw std::invalid_argument("get_view_matrix: up is zero or parallel to the gaze");
  const Eigen::Vector3f t = t_raw.normalized();
  const Eigen::Vector3f e = g.cross(t);
  Eigen::Matrix4f rotate;
  rotate << e.x(), e.y(), e.z(), 0,
            t.x(), t.y(), t.z(), 0,
            -g.x(), -g.y(), -g.z(), 0,
            0, 0, 0, 1;
  Eigen::Matrix4f translate = Eigen::Matrix4f::Identity();
  translate(0, 3) = -eye.x();
  translate(1, 3) = -eye.y();
  translate(2, 3) = -eye.z();
  return rotate * translate;
}
