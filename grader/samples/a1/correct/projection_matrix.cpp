#include <cmath>

#include "a1.h"

// A1T2, a correct submission written differently from the reference: the product
// M_ortho * M_persp->ortho multiplied out by hand, for n = -zNear and f = -zFar.
Eigen::Matrix4f get_projection_matrix(float eye_fov, float aspect_ratio, float zNear, float zFar) {
  const double n = -double(zNear), f = -double(zFar);
  const double top = std::tan(double(eye_fov) / 2.0 * EIGEN_PI / 180.0) * std::abs(n);
  const double right = aspect_ratio * top;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = n / right;  // 2n / (r - l) with l = -r
  p(1, 1) = n / top;
  p(2, 2) = (n + f) / (n - f);
  p(2, 3) = -2.0 * n * f / (n - f);
  p(3, 2) = 1.0;
  return p.cast<float>();
}
