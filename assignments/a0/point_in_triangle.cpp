#include "a0.h"

// A0T3: point_in_triangle
//
// Returns whether the point p lies strictly inside the triangle a, b, c (2D points).
//
// Method (lecture 2): walk the edges in order a->b, b->c, c->a. For each edge from P0 to P1, the
// z component of cross(P1 - P0, p - P0) is positive when p is to the left of the edge and negative
// when it is to the right. p is inside when all three z components have the same sign.
//
// Eigen's cross() is defined for 3D vectors only: lift the points to (x, y, 0) (for example
// Eigen::Vector3f(a.x(), a.y(), 0)), or compute the z component yourself: for 2D vectors u, v it
// is u.x() * v.y() - u.y() * v.x().
//
// Rules:
//   - both windings count: the triangle a, c, b covers the same points as a, b, c (for a
//     clockwise triangle the three z components are all negative);
//   - strictly inside: a point exactly on an edge or a vertex (some z component is 0) is outside,
//     so a zero-area triangle (three points on one line) contains no point. (A2's insideTriangle
//     replaces this rule with the top-left rule, so that neighbouring triangles share edges.)
bool point_in_triangle(const Eigen::Vector2f& p, const Eigen::Vector2f& a, const Eigen::Vector2f& b,
                       const Eigen::Vector2f& c) {
  // TODO A0T3: the three edge tests.
  return false;
}
