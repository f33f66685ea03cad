#include "a0.h"

// A0T4: linear maps of the plane as 3x3 homogeneous matrices (lecture 3).
//
// A linear map of the plane is a 2x2 matrix M; in homogeneous coordinates it becomes
//
//   | M  0 |     so that a point (x, y, 1) goes to (M (x, y), 1).
//   | 0  1 |
//
// Each function returns that 3x3 matrix. Fill an Eigen::Matrix3f with << (row by row), or start
// from Eigen::Matrix3f::Identity() and set entries with m(row, col).

// Scale by sx along x and sy along y: (x, y) -> (sx x, sy y).
Eigen::Matrix3f scale_2d(float sx, float sy) {
  // TODO A0T4: the scale matrix.
  return Eigen::Matrix3f::Identity();
}

// Reflection about the x axis (the mirror is the x axis): (x, y) -> (x, -y).
Eigen::Matrix3f reflect_about_x_axis_2d() {
  // TODO A0T4: the reflection about the x axis.
  return Eigen::Matrix3f::Identity();
}

// Reflection about the y axis (the mirror is the y axis): (x, y) -> (-x, y).
Eigen::Matrix3f reflect_about_y_axis_2d() {
  // TODO A0T4: the reflection about the y axis.
  return Eigen::Matrix3f::Identity();
}

// Shear in x by a (lecture 3): | 1  a |, so (x, y) -> (x + a y, y). Points on the x axis stay put;
//                              | 0  1 |
// the higher a point is, the further it slides in x (a = 1: the unit square becomes a
// parallelogram leaning right, its top edge moved by 1).
Eigen::Matrix3f shear_x_2d(float a) {
  // TODO A0T4: the shear matrix.
  return Eigen::Matrix3f::Identity();
}

// Rotation about the origin by `angle` DEGREES, counter-clockwise:
//
//   R(a) = | cos a  -sin a |     so rotate_2d(90) takes (1, 0) to (0, 1).
//          | sin a   cos a |
//
// std::cos and std::sin take radians: convert first (a = angle * pi / 180).
Eigen::Matrix3f rotate_2d(float angle) {
  // TODO A0T4: the rotation matrix.
  return Eigen::Matrix3f::Identity();
}
