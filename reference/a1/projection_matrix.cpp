#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "a1.h"

// A1T2 reference: the lecture's M_ortho * M_persp->ortho with n = -zNear, f = -zFar.
Eigen::Matrix4f get_projection_matrix(float eye_fov, float aspect_ratio, float zNear, float zFar) {
  if (!(eye_fov > 0 && eye_fov < 180))
    throw std::invalid_argument(fmt::format("get_projection_matrix: eye_fov = {} is not in (0, 180) degrees", eye_fov));
  if (!(aspect_ratio > 0) || !std::isfinite(aspect_ratio))
    throw std::invalid_argument(fmt::format("get_projection_matrix: aspect_ratio = {} is not positive", aspect_ratio));
  if (!(zNear > 0 && zFar > zNear) || !std::isfinite(zFar))
    throw std::invalid_argument(
        fmt::format("get_projection_matrix: needs 0 < zNear < zFar (positive distances), got {} and {}", zNear, zFar));

  const double n = -double(zNear), f = -double(zFar);
  const double t = std::tan(eye_fov * M_PI / 360.0) * zNear, b = -t;
  const double r = aspect_ratio * t, l = -r;

  Eigen::Matrix4d persp_to_ortho;
  persp_to_ortho << n, 0, 0, 0,
                    0, n, 0, 0,
                    0, 0, n + f, -n * f,
                    0, 0, 1, 0;
  Eigen::Matrix4d scale = Eigen::Matrix4d::Identity();
  scale.diagonal() << 2 / (r - l), 2 / (t - b), 2 / (n - f), 1;
  Eigen::Matrix4d translate = Eigen::Matrix4d::Identity();
  translate.block<3, 1>(0, 3) << -(r + l) / 2, -(t + b) / 2, -(n + f) / 2;
  return (scale * translate * persp_to_ortho).cast<float>();
}
