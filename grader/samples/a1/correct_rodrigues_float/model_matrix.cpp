#include <cmath>

#include "a1.h"

constexpr float MY_PI = 3.1415926f;

// A1T1 in the course's style: float, the course's MY_PI, the matrix filled with <<.
Eigen::Matrix4f get_model_matrix(float rotation_angle) {
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  const float angle = rotation_angle / 180.0f * MY_PI;
  model << std::cos(angle), -std::sin(angle), 0, 0,
           std::sin(angle), std::cos(angle), 0, 0,
           0, 0, 1, 0,
           0, 0, 0, 1;
  return model;
}
