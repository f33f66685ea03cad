#include "camera_matrices.h"

#include <Eigen/Geometry>
#include <cmath>

namespace rst {

Eigen::Matrix4f view_matrix(const camera& c) {
  const Eigen::Vector3d eye = c.eye.cast<double>();
  const Eigen::Vector3d g = (c.target.cast<double>() - eye).normalized();
  const Eigen::Vector3d u0 = c.up.cast<double>();
  const Eigen::Vector3d t = (u0 - u0.dot(g) * g).normalized();
  const Eigen::Vector3d r = g.cross(t);
  Eigen::Matrix4d rotation = Eigen::Matrix4d::Identity();
  rotation.block<1, 3>(0, 0) = r.transpose();
  rotation.block<1, 3>(1, 0) = t.transpose();
  rotation.block<1, 3>(2, 0) = -g.transpose();
  Eigen::Matrix4d translate = Eigen::Matrix4d::Identity();
  translate.block<3, 1>(0, 3) = -eye;
  return (rotation * translate).cast<float>();
}

Eigen::Matrix4f projection_matrix(const camera& c, float aspect_ratio) {
  const double n = -double(c.near), f = -double(c.far);
  const double top = std::tan(double(c.fov_y_degrees) * M_PI / 360.0) * std::abs(n), right = aspect_ratio * top;
  Eigen::Matrix4d persp_to_ortho;
  persp_to_ortho << n, 0, 0, 0, 0, n, 0, 0, 0, 0, n + f, -n * f, 0, 0, 1, 0;
  // M_ortho for the symmetric box [-right, right] x [-top, top] x [f, n]: scale after centring on z.
  Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
  ortho(0, 0) = 1 / right;
  ortho(1, 1) = 1 / top;
  ortho(2, 2) = 2 / (n - f);
  ortho(2, 3) = -(n + f) / (n - f);
  return (ortho * persp_to_ortho).cast<float>();
}

}  // namespace rst
