#include <cmath>

#include "a1.h"

// A1T1 with the classic mistake "degrees taken as radians": std::cos and std::sin take radians,
// the angle is in degrees, and it is not converted.
Eigen::Matrix4f get_model_matrix(float rotation_angle) {
  const float c = std::cos(rotation_angle), s = std::sin(rotation_angle);  // the mistake: no * pi / 180
  Eigen::Matrix4f m;
  // clang-format off
  m << c, -s, 0, 0,
       s, c, 0, 0,
       0, 0, 1, 0,
       0, 0, 0, 1;
  // clang-format on
  return m;
}
