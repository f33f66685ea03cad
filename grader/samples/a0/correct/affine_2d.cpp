#include "a0.h"

// A0T5, a correct submission written differently from the reference: the translation column set
// directly, and the composite multiplied from the right.
Eigen::Matrix3f translate_2d(float tx, float ty) {
  Eigen::Matrix3f m = Eigen::Matrix3f::Identity();
  m.col(2).head<2>() << tx, ty;
  return m;
}

Eigen::Matrix3f rotate_about_2d(const Eigen::Vector2f& c, float angle) {
  Eigen::Matrix3f m = translate_2d(-c.x(), -c.y());
  m = rotate_2d(angle) * m;
  m = translate_2d(c.x(), c.y()) * m;
  return m;
}
