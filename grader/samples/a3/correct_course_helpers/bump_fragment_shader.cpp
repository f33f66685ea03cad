#include <algorithm>
#include <cmath>

#include "a3.h"

// A3T4 with the course's variable names: the TBN matrix filled row by row with <<, dU and dV from
// the height map one texel on, ln = (-dU, -dV, 1).
Eigen::Vector3f bump_normal(const fragment_shader_payload& payload) {
  using namespace a3_shading;
  Eigen::Vector3f n = payload.normal.normalized();
  if (payload.texture == nullptr) return n;
  Eigen::Vector3f t = Eigen::Vector3f(0, 1, 0).cross(n);
  if (t.norm() < 1e-6f)
    t = Eigen::Vector3f(1, 0, 0);
  else
    t.normalize();
  Eigen::Vector3f b = n.cross(t);
  Eigen::Matrix3f TBN;
  TBN << t.x(), b.x(), n.x(),
         t.y(), b.y(), n.y(),
         t.z(), b.z(), n.z();
  const Texture& tex = *payload.texture;
  float u = payload.tex_coords.x(), v = payload.tex_coords.y();
  float w = tex.width, h = tex.height;
  float dU = kh * kn * (height(tex, u + 1.0f / w, v) - height(tex, u, v));
  float dV = kh * kn * (height(tex, u, v + 1.0f / h) - height(tex, u, v));
  Eigen::Vector3f ln(-dU, -dV, 1.0f);
  return (TBN * ln).normalized();
}

Eigen::Vector3f bump_fragment_shader(const fragment_shader_payload& payload) {
  fragment_shader_payload bumped = payload;
  bumped.normal = bump_normal(payload);
  return normal_fragment_shader(bumped);
}
