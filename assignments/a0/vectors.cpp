#include "a0.h"

// A0T2: vector basics (lecture 2). All four functions work on 3D vectors; a 2D vector is (x, y, 0).
// You may use Eigen's a.dot(b), a.cross(b), a.norm() and a.normalized(), or write the formulas out.

// Returns a . b = ax bx + ay by + az bz.
float dot_product(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  // TODO A0T2: the dot product.
  return 0.0f;
}

// Returns the angle between a and b in RADIANS, in [0, pi]:
//
//   theta = acos( a . b / (|a| |b|) )
//
// Rules:
//   - rounding can push the cosine a hair outside [-1, 1] (parallel vectors), where acos returns
//     NaN: clamp it to [-1, 1] first;
//   - a zero vector has no direction: throw std::invalid_argument saying so (#include <stdexcept>).
float angle_between(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  // TODO A0T2: the angle from the dot product.
  return 0.0f;
}

// Returns the projection of b onto a, the lecture's b_perp (the part of b along a):
//
//   b_perp = (a_hat . b) a_hat,   a_hat = a / |a|
//
// Its length is |b| cos(theta); it points along a when the angle is below 90 degrees and against
// a when it is above. b - b_perp is the part of b perpendicular to a. Only a's direction matters:
// project_onto(b, 5 a) == project_onto(b, a).
// Rule: a zero vector a has no direction: throw std::invalid_argument saying so.
Eigen::Vector3f project_onto(const Eigen::Vector3f& b, const Eigen::Vector3f& a) {
  // TODO A0T2: normalise a, then scale it by a_hat . b.
  return Eigen::Vector3f::Zero();
}

// Returns the cross product a x b (right-handed: x cross y = z):
//
//   a x b = ( ay bz - az by,  az bx - ax bz,  ax by - ay bx )
//
// It is perpendicular to a and b, its length is |a| |b| sin(theta), and b x a = -(a x b).
Eigen::Vector3f cross_product(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  // TODO A0T2: the cross product.
  return Eigen::Vector3f::Zero();
}
