#include <cmath>

#include "a0.h"

// A0T4, each matrix started from the identity and set entry by entry.
Eigen::Matrix3f scale_2d(float sx, float sy) {
  Eigen::Matrix3f m = Eigen::Matrix3f::Identity();
  m(0, 0) = sx;
  m(1, 1) = sy;
  return m;
}

Eigen::Matrix3f reflect_about_x_axis_2d() { return scale_2d(1, -1); }

Eigen::Matrix3f reflect_about_y_axis_2d() { return scale_2d(-1, 1); }

Eigen::Matrix3f shear_x_2d(float a) {
  Eigen::Matrix3f m = Eigen::Matrix3f::Identity();
  m(0, 1) = a;
  return m;
}

Eigen::Matrix3f rotate_2d(float angle) {
  const float rad = angle * 3.14159265358979f / 180.0f;
  Eigen::Matrix3f m = Eigen::Matrix3f::Identity();
  m(0, 0) = std::cos(rad);
  m(0, 1) = -std::sin(rad);
  m(1, 0) = std::sin(rad);
  m(1, 1) = std::cos(rad);
  return m;
}
