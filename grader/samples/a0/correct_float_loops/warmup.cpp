#include <cmath>

#include "a0.h"

// A0T1, in float as the course's warm-up writes it: R and T filled with <<, then T * R * p.
Eigen::Vector3f rotate_then_translate(const Eigen::Vector3f& p, float angle, float tx, float ty) {
  const float pi = std::acos(-1.0f);
  const float rad = angle / 180.0f * pi;
  Eigen::Matrix3f rot, trans;
  rot << std::cos(rad), -std::sin(rad), 0,
         std::sin(rad), std::cos(rad), 0,
         0, 0, 1;
  trans << 1, 0, tx,
           0, 1, ty,
           0, 0, 1;
  return trans * rot * p;
}
