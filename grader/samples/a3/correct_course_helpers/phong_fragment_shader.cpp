#include <algorithm>
#include <cmath>

#include "a3.h"

// A3T2 with the course's variable names: La, Ld, Ls per channel with cwiseProduct, the light's
// energy divided by r^2, the ambient term added once after the loop.
Eigen::Vector3f phong_fragment_shader(const fragment_shader_payload& payload) {
  using namespace a3_shading;
  Eigen::Vector3f kd = payload.color;
  Eigen::Vector3f point = payload.view_pos;
  Eigen::Vector3f normal = payload.normal.normalized();

  Eigen::Vector3f result_color = {0, 0, 0};
  Eigen::Vector3f view_dir = (eye_pos - point).normalized();
  for (auto& light : lights) {
    Eigen::Vector3f light_dir = light.position - point;
    float r2 = light_dir.dot(light_dir);
    light_dir.normalize();
    Eigen::Vector3f half = (light_dir + view_dir).normalized();
    Eigen::Vector3f Ld = kd.cwiseProduct(light.intensity / r2) * std::max(0.0f, normal.dot(light_dir));
    Eigen::Vector3f Ls = ks.cwiseProduct(light.intensity / r2) * std::pow(std::max(0.0f, normal.dot(half)), p);
    result_color += Ld + Ls;
  }
  Eigen::Vector3f La = ka.cwiseProduct(amb_light_intensity);
  result_color += La;
  return result_color * 255.f;
}
