#include "a0.h"

// A0T3, a correct submission written differently from the reference: barycentric coordinates,
// all strictly positive.
bool point_in_triangle(const Eigen::Vector2f& p, const Eigen::Vector2f& a, const Eigen::Vector2f& b,
                       const Eigen::Vector2f& c) {
  const Eigen::Vector2d v0 = (b - a).cast<double>(), v1 = (c - a).cast<double>(), v2 = (p - a).cast<double>();
  const double det = v0.x() * v1.y() - v1.x() * v0.y();
  if (det == 0) return false;
  const double beta = (v2.x() * v1.y() - v1.x() * v2.y()) / det;
  const double gamma = (v0.x() * v2.y() - v2.x() * v0.y()) / det;
  return beta > 0 && gamma > 0 && beta + gamma < 1;
}
