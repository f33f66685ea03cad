#include "a0.h"

// A0T3, the lecture's three cross products on points lifted to (x, y, 0) with Eigen's cross():
// inside when all three z components are positive, or all three negative.
bool point_in_triangle(const Eigen::Vector2f& p, const Eigen::Vector2f& a, const Eigen::Vector2f& b,
                       const Eigen::Vector2f& c) {
  const Eigen::Vector3f P(p.x(), p.y(), 0), A(a.x(), a.y(), 0), B(b.x(), b.y(), 0), C(c.x(), c.y(), 0);
  const float z1 = (B - A).cross(P - A).z();
  const float z2 = (C - B).cross(P - B).z();
  const float z3 = (A - C).cross(P - C).z();
  return (z1 > 0 && z2 > 0 && z3 > 0) || (z1 < 0 && z2 < 0 && z3 < 0);
}
