#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "a0.h"

// A0T2 reference: the formulas written out in double precision.

float dot_product(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return float(double(a.x()) * b.x() + double(a.y()) * b.y() + double(a.z()) * b.z());
}

float angle_between(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  const Eigen::Vector3d ad = a.cast<double>(), bd = b.cast<double>();
  const double na = ad.norm(), nb = bd.norm();
  if (!(na > 0.0) || !(nb > 0.0))
    throw std::invalid_argument("angle_between: a zero vector has no direction, so no angle");
  return float(std::acos(std::clamp(ad.dot(bd) / (na * nb), -1.0, 1.0)));
}

Eigen::Vector3f project_onto(const Eigen::Vector3f& b, const Eigen::Vector3f& a) {
  const Eigen::Vector3d ad = a.cast<double>();
  if (!(ad.norm() > 0.0)) throw std::invalid_argument("project_onto: cannot project onto the zero vector");
  const Eigen::Vector3d a_hat = ad.normalized();
  return (a_hat.dot(b.cast<double>()) * a_hat).cast<float>();
}

Eigen::Vector3f cross_product(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return (a.cast<double>().cross(b.cast<double>())).cast<float>();
}
