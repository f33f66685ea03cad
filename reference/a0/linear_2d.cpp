#include <cmath>

#include "a0.h"

// A0T4 reference.

Eigen::Matrix3f scale_2d(float sx, float sy) {
  Eigen::Matrix3f m;
  // clang-format off
  m << sx, 0, 0,
       0, sy, 0,
       0, 0, 1;
  // clang-format on
  return m;
}

Eigen::Matrix3f reflect_about_x_axis_2d() { return scale_2d(1, -1); }

Eigen::Matrix3f reflect_about_y_axis_2d() { return scale_2d(-1, 1); }

Eigen::Matrix3f shear_x_2d(float a) {
  Eigen::Matrix3f m;
  // clang-format off
  m << 1, a, 0,
       0, 1, 0,
       0, 0, 1;
  // clang-format on
  return m;
}

Eigen::Matrix3f rotate_2d(float angle) {
  const double a = angle * M_PI / 180.0;
  const float c = float(std::cos(a)), s = float(std::sin(a));
  Eigen::Matrix3f m;
  // clang-format off
  m << c, -s, 0,
       s, c, 0,
       0, 0, 1;
  // clang-format on
  return m;
}
