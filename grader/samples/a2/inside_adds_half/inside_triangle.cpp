#include <Eigen/Dense>

#include "a2.h"

// A2T1 ported from a course solution, whose insideTriangle took a pixel's integer coordinates and
// tested its centre: the half pixel is added here.
bool insideTriangle(float x, float y, const Eigen::Vector3f* _v) {
  Eigen::Vector3f p(x + 0.5f, y + 0.5f, 0);
  Eigen::Vector3f a(_v[0].x(), _v[0].y(), 0), b(_v[1].x(), _v[1].y(), 0), c(_v[2].x(), _v[2].y(), 0);
  float z1 = (b - a).cross(p - a).z();
  float z2 = (c - b).cross(p - b).z();
  float z3 = (a - c).cross(p - c).z();
  return (z1 > 0 && z2 > 0 && z3 > 0) || (z1 < 0 && z2 < 0 && z3 < 0);
}
