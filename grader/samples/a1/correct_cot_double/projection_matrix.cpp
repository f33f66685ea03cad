#include <cmath>

#include "a1.h"

// A1T2 as one matrix in double, written with the cotangent of half the fov: the lecture's
// M_ortho * M_persp->ortho for n = -zNear, f = -zFar, entry by entry
// (n / r = -cot / aspect, n / t = -cot, near plane to NDC z = +1).
Eigen::Matrix4f get_projection_matrix(float eye_fov, float aspect_ratio, float zNear, float zFar) {
  const double cot = 1.0 / std::tan(double(eye_fov) / 360.0 * M_PI);
  const double zn = zNear, zf = zFar;
  Eigen::Matrix4d p;
  p << -cot / aspect_ratio, 0, 0, 0,
       0, -cot, 0, 0,
       0, 0, -(zn + zf) / (zf - zn), -2.0 * zn * zf / (zf - zn),
       0, 0, 1, 0;
  return p.cast<float>();
}
