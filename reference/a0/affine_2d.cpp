#include "a0.h"

// A0T5 reference.

Eigen::Matrix3f translate_2d(float tx, float ty) {
  Eigen::Matrix3f m;
  // clang-format off
  m << 1, 0, tx,
       0, 1, ty,
       0, 0, 1;
  // clang-format on
  return m;
}

Eigen::Matrix3f rotate_about_2d(const Eigen::Vector2f& c, float angle) {
  return translate_2d(c.x(), c.y()) * rotate_2d(angle) * translate_2d(-c.x(), -c.y());
}
