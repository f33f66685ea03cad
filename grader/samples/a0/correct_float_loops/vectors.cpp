#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "a0.h"

// A0T2, the formulas written out component by component in float.
float dot_product(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return a.x() * b.x() + a.y() * b.y() + a.z() * b.z();
}

float angle_between(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  const float la = std::sqrt(dot_product(a, a)), lb = std::sqrt(dot_product(b, b));
  if (la == 0.0f || lb == 0.0f) throw std::invalid_argument("angle_between: zero vector");
  float c = dot_product(a, b) / (la * lb);
  c = std::min(1.0f, std::max(-1.0f, c));
  return std::acos(c);
}

Eigen::Vector3f project_onto(const Eigen::Vector3f& b, const Eigen::Vector3f& a) {
  const float len = std::sqrt(dot_product(a, a));
  if (len == 0.0f) throw std::invalid_argument("project_onto: cannot project onto a zero vector");
  const Eigen::Vector3f a_hat = a / len;
  return dot_product(a_hat, b) * a_hat;
}

Eigen::Vector3f cross_product(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return Eigen::Vector3f(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(), a.x() * b.y() - a.y() * b.x());
}
