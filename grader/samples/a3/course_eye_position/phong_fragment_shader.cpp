#include <algorithm>
#include <cmath>

#include "a3.h"

// A3T2 written from the course skeleton's phong_fragment_shader (its names: ka, kd, ks,
// amb_light_intensity, eye_pos, the light loop, result_color), following the skeleton's
// convention of the eye at (0, 0, 10) against the view-space points; the ambient term is once.
Eigen::Vector3f phong_fragment_shader(const fragment_shader_payload& payload) {
  using namespace a3_shading;
  Eigen::Vector3f kd = payload.color;
  Eigen::Vector3f eye_pos{0, 0, 10};  // the course skeleton's eye
  Eigen::Vector3f color = payload.color;
  Eigen::Vector3f point = payload.view_pos;
  Eigen::Vector3f normal = payload.normal;

  Eigen::Vector3f result_color = ka.cwiseProduct(amb_light_intensity);
  for (auto& light : lights) {
    Eigen::Vector3f l = (light.position - point).normalized();
    Eigen::Vector3f v = (eye_pos - point).normalized();
    Eigen::Vector3f h = (l + v).normalized();
    float r2 = (light.position - point).dot(light.position - point);
    Eigen::Vector3f diffuse = kd.cwiseProduct(light.intensity / r2) * std::max(0.0f, normal.dot(l));
    Eigen::Vector3f specular = ks.cwiseProduct(light.intensity / r2) * std::pow(std::max(0.0f, normal.dot(h)), p);
    result_color += diffuse + specular;
  }
  (void)color;
  return result_color * 255.f;
}
