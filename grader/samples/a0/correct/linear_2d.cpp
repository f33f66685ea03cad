#include <Eigen/Geometry>

#include "a0.h"

// A0T4, a correct submission written differently from the reference: diagonal matrices and
// Eigen's Rotation2D.
Eigen::Matrix3f scale_2d(float sx, float sy) { return Eigen::Vector3f(sx, sy, 1).asDiagonal(); }
Eigen::Matrix3f reflect_about_x_axis_2d() { return Eigen::Vector3f(1, -1, 1).asDiagonal(); }
Eigen::Matrix3f reflect_about_y_axis_2d() { return Eigen::Vector3f(-1, 1, 1).asDiagonal(); }

Eigen::Matrix3f shear_x_2d(float a) {
  Eigen::Matrix3f m = Eigen::Matrix3f::Identity();
  m(0, 1) = a;
  return m;
}

Eigen::Matrix3f rotate_2d(float angle) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  m.topLeftCorner<2, 2>() = Eigen::Rotation2Dd(angle * EIGEN_PI / 180.0).toRotationMatrix();
  return m.cast<float>();
}
