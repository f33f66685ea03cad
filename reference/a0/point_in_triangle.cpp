#include "a0.h"

// A0T3 reference: the z components of the three edge cross products, all strictly of one sign.
namespace {
double cross_z(const Eigen::Vector2f& from, const Eigen::Vector2f& to, const Eigen::Vector2f& p) {
  const Eigen::Vector3d edge(double(to.x()) - from.x(), double(to.y()) - from.y(), 0.0);
  const Eigen::Vector3d rel(double(p.x()) - from.x(), double(p.y()) - from.y(), 0.0);
  return edge.cross(rel).z();
}
}  // namespace

bool point_in_triangle(const Eigen::Vector2f& p, const Eigen::Vector2f& a, const Eigen::Vector2f& b,
                       const Eigen::Vector2f& c) {
  const double z0 = cross_z(a, b, p), z1 = cross_z(b, c, p), z2 = cross_z(c, a, p);
  return (z0 > 0 && z1 > 0 && z2 > 0) || (z0 < 0 && z1 < 0 && z2 < 0);
}
