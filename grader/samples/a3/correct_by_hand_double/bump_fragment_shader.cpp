#include <cmath>

#include "a3.h"

// A3T4 in double: the tangent frame as the columns of the TBN matrix, the slope by forward
// differences of one texel, the bent normal TBN (-dU, -dV, 1), normalised.
Eigen::Vector3f bump_normal(const fragment_shader_payload& payload) {
  const Eigen::Vector3d n = payload.normal.cast<double>().normalized();
  if (!payload.texture) return n.cast<float>();
  const Eigen::Vector3d y_cross_n = Eigen::Vector3d::UnitY().cross(n);
  const Eigen::Vector3d t = y_cross_n.norm() < 1e-6 ? Eigen::Vector3d::UnitX() : y_cross_n.normalized();
  Eigen::Matrix3d tbn;
  tbn.col(0) = t;
  tbn.col(1) = n.cross(t);
  tbn.col(2) = n;
  const Texture& map = *payload.texture;
  const float u = payload.tex_coords.x(), v = payload.tex_coords.y();
  const double h = a3_shading::height(map, u, v);
  const double scale = double(a3_shading::kh) * a3_shading::kn;
  const double dU = scale * (a3_shading::height(map, u + 1.0f / map.width, v) - h);
  const double dV = scale * (a3_shading::height(map, u, v + 1.0f / map.height) - h);
  return (tbn * Eigen::Vector3d(-dU, -dV, 1)).normalized().cast<float>();
}

Eigen::Vector3f bump_fragment_shader(const fragment_shader_payload& payload) {
  fragment_shader_payload bumped = payload;
  bumped.normal = bump_normal(payload);
  return normal_fragment_shader(bumped);
}
