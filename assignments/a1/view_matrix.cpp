#include "a1.h"

// A1T4 (optional): get_view_matrix
//
// Returns the lecture's camera (view) transform M_view = R_view * T_view for a camera at `eye`
// looking along `gaze` with up direction `up`:
//   T_view translates the eye to the origin;
//   R_view rotates gaze to -z and up to +y (and g x t to +x). Its inverse is easy to write down:
//   its columns are g x t, t and -g (unit vectors); a rotation's inverse is its transpose.
//
// Rules: gaze and up need not be unit vectors, and up need not be perpendicular to gaze (use the
// part of up that is perpendicular to gaze). A zero gaze, or an up parallel to the gaze, has no
// answer: throw std::invalid_argument saying which. The course's own view matrix (a translation,
// framework/course/camera.h) is the case gaze = (0, 0, -1), up = (0, 1, 0).
Eigen::Matrix4f get_view_matrix(Eigen::Vector3f eye, Eigen::Vector3f gaze, Eigen::Vector3f up) {
  // TODO A1T4: build R_view and T_view and return R_view * T_view.
  return Eigen::Matrix4f::Identity();
}
