#include <cmath>

#include "a1.h"

// A1T2 written from the course's skeleton (the squash matrix, then the orthographic one), with n =
// zNear and f = zFar as given, and the z scale made positive: 2 / (f - n).
Eigen::Matrix4f get_projection_matrix(float eye_fov, float aspect_ratio, float zNear, float zFar) {
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();
  float n = zNear, f = zFar;
  float angle = eye_fov / 2 / 180.0f * float(EIGEN_PI);
  float t = std::tan(angle) * std::abs(n);
  float r = aspect_ratio * t;
  float b = -t, l = -r;

  Eigen::Matrix4f persp_to_ortho;
  persp_to_ortho << n, 0, 0, 0,
                    0, n, 0, 0,
                    0, 0, n + f, -n * f,
                    0, 0, 1, 0;
  Eigen::Matrix4f ortho_translate;
  ortho_translate << 1, 0, 0, -(r + l) / 2,
                     0, 1, 0, -(t + b) / 2,
                     0, 0, 1, -(n + f) / 2,
                     0, 0, 0, 1;
  Eigen::Matrix4f ortho_scale;
  ortho_scale << 2 / (r - l), 0, 0, 0,
                 0, 2 / (t - b), 0, 0,
                 0, 0, 2 / (f - n), 0,
                 0, 0, 0, 1;
  projection = ortho_scale * ortho_translate * persp_to_ortho;
  return projection;
}
