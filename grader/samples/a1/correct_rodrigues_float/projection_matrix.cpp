#include <cmath>

#include "a1.h"

// A1T2 as the lecture builds it: M_persp->ortho, then M_ortho = scale * translate, in float, with
// n = -zNear and f = -zFar (the camera looks down -z).
Eigen::Matrix4f get_projection_matrix(float eye_fov, float aspect_ratio, float zNear, float zFar) {
  const float n = -zNear, f = -zFar;
  const float half = eye_fov / 2.0f / 180.0f * 3.1415926f;
  const float t = std::tan(half) * zNear, b = -t;
  const float r = t * aspect_ratio, l = -r;

  Eigen::Matrix4f persp;
  persp << n, 0, 0, 0,
           0, n, 0, 0,
           0, 0, n + f, -n * f,
           0, 0, 1, 0;
  Eigen::Matrix4f scale;
  scale << 2 / (r - l), 0, 0, 0,
           0, 2 / (t - b), 0, 0,
           0, 0, 2 / (n - f), 0,
           0, 0, 0, 1;
  Eigen::Matrix4f translate;
  translate << 1, 0, 0, -(r + l) / 2,
               0, 1, 0, -(t + b) / 2,
               0, 0, 1, -(n + f) / 2,
               0, 0, 0, 1;
  return scale * translate * persp;
}
