#include <cmath>

#include "a1.h"

// A1T1 reference: rotation about z by rotation_angle degrees.
Eigen::Matrix4f get_model_matrix(float rotation_angle) {
  const double a = rotation_angle * M_PI / 180.0;
  const float c = float(std::cos(a)), s = float(std::sin(a));
  Eigen::Matrix4f model;
  model << c, -s, 0, 0,
           s, c, 0, 0,
           0, 0, 1, 0,
           0, 0, 0, 1;
  return model;
}
