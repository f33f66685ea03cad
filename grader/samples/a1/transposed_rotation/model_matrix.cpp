#include <cmath>

#include "a1.h"

// A1T1 with the classic mistake "transposed rotation": the minus sign is on the wrong sin, which
// rotates clockwise (by -angle).
Eigen::Matrix4f get_model_matrix(float rotation_angle) {
  const float a = rotation_angle * float(EIGEN_PI) / 180.0f;
  const float c = std::cos(a), s = std::sin(a);
  Eigen::Matrix4f m;
  // clang-format off
  m << c, s, 0, 0,  // the mistake: R^T, [cos sin, -sin cos]
       -s, c, 0, 0,
       0, 0, 1, 0,
       0, 0, 0, 1;
  // clang-format on
  return m;
}
