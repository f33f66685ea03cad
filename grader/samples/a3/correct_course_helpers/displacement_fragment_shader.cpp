#include <algorithm>
#include <cmath>

#include "a3.h"

// A3T5 in the course's shape: the point moved along the unit normal by kn * height / 255, the
// normal bent by bump_normal (A3T4), then the Blinn-Phong loop written out here.
Eigen::Vector3f displacement_fragment_shader(const fragment_shader_payload& payload) {
  using namespace a3_shading;
  Eigen::Vector3f kd = payload.color;
  Eigen::Vector3f point = payload.view_pos;
  Eigen::Vector3f normal = payload.normal.normalized();
  if (payload.texture) {
    float h = height(*payload.texture, payload.tex_coords.x(), payload.tex_coords.y());
    point = point + kn * normal * h / 255.0f;
    normal = bump_normal(payload);
  }

  Eigen::Vector3f result_color = {0, 0, 0};
  Eigen::Vector3f view_dir = (eye_pos - point).normalized();
  for (auto& light : lights) {
    Eigen::Vector3f light_dir = light.position - point;
    float r2 = light_dir.squaredNorm();
    light_dir.normalize();
    Eigen::Vector3f half = (light_dir + view_dir).normalized();
    result_color += kd.cwiseProduct(light.intensity / r2) * std::max(0.0f, normal.dot(light_dir));
    result_color += ks.cwiseProduct(light.intensity / r2) * std::pow(std::max(0.0f, normal.dot(half)), p);
  }
  result_color += ka.cwiseProduct(amb_light_intensity);
  return result_color * 255.f;
}
