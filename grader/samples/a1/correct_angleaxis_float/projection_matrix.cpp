#include <cmath>

#include "a1.h"

// A1T2: M_persp->ortho, then one M_ortho with scale and translation in the same matrix, in float;
// n = -zNear, f = -zFar, the half-angle taken in radians first.
Eigen::Matrix4f get_projection_matrix(float eye_fov, float aspect_ratio, float zNear, float zFar) {
  const float fov = eye_fov * float(EIGEN_PI) / 180.0f;
  const float n = -zNear, f = -zFar;
  const float top = std::abs(n) * std::tan(fov / 2), bottom = -top;
  const float right = aspect_ratio * top, left = -right;
  Eigen::Matrix4f squeeze = Eigen::Matrix4f::Zero();
  squeeze(0, 0) = n;
  squeeze(1, 1) = n;
  squeeze(2, 2) = n + f;
  squeeze(2, 3) = -n * f;
  squeeze(3, 2) = 1;
  Eigen::Matrix4f ortho = Eigen::Matrix4f::Identity();
  ortho(0, 0) = 2 / (right - left);
  ortho(1, 1) = 2 / (top - bottom);
  ortho(2, 2) = 2 / (n - f);
  ortho(0, 3) = -(right + left) / (right - left);
  ortho(1, 3) = -(top + bottom) / (top - bottom);
  ortho(2, 3) = -(n + f) / (n - f);
  return ortho * squeeze;
}
