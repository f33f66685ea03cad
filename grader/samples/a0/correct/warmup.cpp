#include <Eigen/Geometry>

#include "a0.h"

// A0T1, a correct submission written differently from the reference: Eigen's 2D transforms.
Eigen::Vector3f rotate_then_translate(const Eigen::Vector3f& p, float angle, float tx, float ty) {
  const Eigen::Affine2d m = Eigen::Translation2d(tx, ty) * Eigen::Rotation2Dd(angle * EIGEN_PI / 180.0);
  return (m.matrix() * p.cast<double>()).cast<float>();
}
