#include <cmath>

#include "a3.h"

// A3T4 written from the course skeleton's bump_fragment_shader (its names: x, y, z, t, b, TBN,
// dU, dV, ln), following the skeleton's convention for the tangent,
// t = (x y / sqrt(x^2 + z^2), sqrt(x^2 + z^2), z y / sqrt(x^2 + z^2)).
Eigen::Vector3f bump_normal(const fragment_shader_payload& payload) {
  using namespace a3_shading;
  Eigen::Vector3f normal = payload.normal.normalized();
  if (!payload.texture) return normal;
  float x = normal.x(), y = normal.y(), z = normal.z();
  Eigen::Vector3f t{x * y / std::sqrt(x * x + z * z), std::sqrt(x * x + z * z), z * y / std::sqrt(x * x + z * z)};
  Eigen::Vector3f b = normal.cross(t);
  Eigen::Matrix3f TBN;
  TBN << t.x(), b.x(), normal.x(), t.y(), b.y(), normal.y(), t.z(), b.z(), normal.z();
  float u = payload.tex_coords.x(), v = payload.tex_coords.y();
  float w = payload.texture->width, h = payload.texture->height;
  float dU = kh * kn * (height(*payload.texture, u + 1.0f / w, v) - height(*payload.texture, u, v));
  float dV = kh * kn * (height(*payload.texture, u, v + 1.0f / h) - height(*payload.texture, u, v));
  Eigen::Vector3f ln{-dU, -dV, 1.0f};
  return (TBN * ln).normalized();
}

Eigen::Vector3f bump_fragment_shader(const fragment_shader_payload& payload) {
  fragment_shader_payload bumped = payload;
  bumped.normal = bump_normal(payload);
  return normal_fragment_shader(bumped);
}
