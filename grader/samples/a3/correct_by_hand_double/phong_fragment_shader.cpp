#include <algorithm>
#include <cmath>

#include "a3.h"

// A3T2 with Eigen arrays (per channel by construction): the ambient term first, then for each
// light E = I / r^2 and E * (kd max(0, n.l) + ks max(0, n.h)^p), h from l and v.
Eigen::Vector3f phong_fragment_shader(const fragment_shader_payload& payload) {
  using namespace a3_shading;
  const Eigen::Vector3f n = payload.normal.normalized();
  const Eigen::Vector3f v = (eye_pos - payload.view_pos).normalized();
  Eigen::Array3f light_sum = ka.array() * amb_light_intensity.array();
  for (const light& source : lights) {
    const Eigen::Vector3f d = source.position - payload.view_pos;
    const float distance = d.norm();
    const Eigen::Vector3f l = d / distance;
    const Eigen::Vector3f h = (l + v).normalized();
    const Eigen::Array3f energy = source.intensity.array() / (distance * distance);
    light_sum += energy * (payload.color.array() * std::max(0.0f, n.dot(l)) + ks.array() * std::pow(std::max(0.0f, n.dot(h)), p));
  }
  return 255.0f * light_sum.matrix();
}
