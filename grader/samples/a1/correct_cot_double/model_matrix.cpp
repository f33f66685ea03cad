#include <cmath>

#include "a1.h"

// A1T1 in double: only the upper-left 2x2 block differs from the identity.
Eigen::Matrix4f get_model_matrix(float rotation_angle) {
  const double theta = double(rotation_angle) * M_PI / 180.0;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<2, 2>(0, 0) << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  return m.cast<float>();
}
