#include "a0.h"

// A0T5: the translation filled with <<, the rotation about c as T(c) R T(-c).
Eigen::Matrix3f translate_2d(float tx, float ty) {
  Eigen::Matrix3f m;
  m << 1, 0, tx,
       0, 1, ty,
       0, 0, 1;
  return m;
}

Eigen::Matrix3f rotate_about_2d(const Eigen::Vector2f& c, float angle) {
  return translate_2d(c.x(), c.y()) * rotate_2d(angle) * translate_2d(-c.x(), -c.y());
}
