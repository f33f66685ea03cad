#include <Eigen/Dense>

#include "a2.h"

// A2T1 as the course's homework often writes it: Vector3f edges straight from _v, the point at
// z = 1 (the z components do not enter the cross product's z), and "same sign" tested by the
// products of neighbouring cross products. Strict: a point on an edge is outside.
bool insideTriangle(float x, float y, const Eigen::Vector3f* _v) {
  const Eigen::Vector3f P(x, y, 1.0f);
  const Eigen::Vector3f AB = _v[1] - _v[0], BC = _v[2] - _v[1], CA = _v[0] - _v[2];
  const Eigen::Vector3f AP = P - _v[0], BP = P - _v[1], CP = P - _v[2];
  const float c1 = AB.cross(AP).z();
  const float c2 = BC.cross(BP).z();
  const float c3 = CA.cross(CP).z();
  return c1 * c2 > 0 && c2 * c3 > 0;
}
