#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "a0.h"

// A0T2, a correct submission written differently from the reference: Eigen's own operations.
float dot_product(const Eigen::Vector3f& a, const Eigen::Vector3f& b) { return a.dot(b); }

float angle_between(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  if (a.isZero(0) || b.isZero(0)) throw std::invalid_argument("angle_between: zero vector");
  const float c = a.normalized().dot(b.normalized());
  return std::acos(std::clamp(c, -1.0f, 1.0f));
}

Eigen::Vector3f project_onto(const Eigen::Vector3f& b, const Eigen::Vector3f& a) {
  if (a.isZero(0)) throw std::invalid_argument("project_onto: zero vector");
  return a * (a.dot(b) / a.squaredNorm());
}

Eigen::Vector3f cross_product(const Eigen::Vector3f& a, const Eigen::Vector3f& b) { return a.cross(b); }
