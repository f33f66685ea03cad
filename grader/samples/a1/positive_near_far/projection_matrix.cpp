#include <cmath>

#include "a1.h"

// A1T2 with the classic mistake "positive n and f": zNear and zFar go into the lecture's matrix as
// n and f without the minus sign. The camera looks down -z, so x' = n x / z gets the wrong sign
// for both x and y: the picture turns by 180 degrees.
Eigen::Matrix4f get_projection_matrix(float eye_fov, float aspect_ratio, float zNear, float zFar) {
  const float n = zNear, f = zFar;  // the mistake: n = -zNear and f = -zFar are meant
  const float t = std::tan(eye_fov / 2.0f * float(EIGEN_PI) / 180.0f) * std::abs(n), b = -t;
  const float r = aspect_ratio * t, l = -r;
  Eigen::Matrix4f persp;
  // clang-format off
  persp << n, 0, 0, 0,
           0, n, 0, 0,
           0, 0, n + f, -n * f,
           0, 0, 1, 0;
  // clang-format on
  Eigen::Matrix4f scale = Eigen::Matrix4f::Identity();
  scale.diagonal() << 2 / (r - l), 2 / (t - b), 2 / (n - f), 1;
  Eigen::Matrix4f translate = Eigen::Matrix4f::Identity();
  translate.block<3, 1>(0, 3) << -(r + l) / 2, -(t + b) / 2, -(n + f) / 2;
  return scale * translate * persp;
}
