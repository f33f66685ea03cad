#include <algorithm>
#include <cmath>

#include "a3.h"

// A3T3 as the course writes it: the texture's colour as kd (0..1), then the whole Blinn-Phong loop
// again with that kd.
Eigen::Vector3f texture_fragment_shader(const fragment_shader_payload& payload) {
  using namespace a3_shading;
  Eigen::Vector3f return_color = {0, 0, 0};
  if (payload.texture) {
    return_color = payload.texture->getColor(payload.tex_coords.x(), payload.tex_coords.y());
  }
  Eigen::Vector3f kd = payload.texture ? Eigen::Vector3f(return_color / 255.f) : payload.color;
  Eigen::Vector3f point = payload.view_pos;
  Eigen::Vector3f normal = payload.normal.normalized();

  Eigen::Vector3f result_color = ka.cwiseProduct(amb_light_intensity);
  Eigen::Vector3f view_dir = (eye_pos - point).normalized();
  for (auto& light : lights) {
    Eigen::Vector3f light_dir = light.position - point;
    float r2 = light_dir.squaredNorm();
    light_dir.normalize();
    Eigen::Vector3f half = (light_dir + view_dir).normalized();
    result_color += kd.cwiseProduct(light.intensity / r2) * std::max(0.0f, normal.dot(light_dir));
    result_color += ks.cwiseProduct(light.intensity / r2) * std::pow(std::max(0.0f, normal.dot(half)), p);
  }
  return result_color * 255.f;
}
