#pragma once

#include <Eigen/Core>

// The course's view matrix: a camera at eye_pos looking down -z with +y up, which is a
// translation by -eye_pos. (A1T4 builds the general one, get_view_matrix(eye, gaze, up).)
inline Eigen::Matrix4f get_view_matrix(Eigen::Vector3f eye_pos) {
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  view.block<3, 1>(0, 3) = -eye_pos;
  return view;
}
