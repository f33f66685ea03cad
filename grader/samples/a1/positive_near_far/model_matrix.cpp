#include <Eigen/Geometry>
#include <cmath>

#include "a1.h"

// A1T1, a correct submission written differently from the reference: Eigen's AngleAxis in double.
Eigen::Matrix4f get_model_matrix(float rotation_angle) {
  const double radians = double(rotation_angle) / 180.0 * EIGEN_PI;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(radians, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return m.cast<float>();
}
