#include <algorithm>
#include <cmath>

#include "a3.h"

// A3T2 ported from a course solution (its names: ka, kd, ks, amb_light_intensity, eye_pos, the light
// loop, result_color), with both of the skeleton's lighting conventions: the eye at (0, 0, 10)
// against the view-space points, and the ambient term inside the light loop.
Eigen::Vector3f phong_fragment_shader(const fragment_shader_payload& payload) {
  using namespace a3_shading;
  Eigen::Vector3f kd = payload.color;
  Eigen::Vector3f eye_pos{0, 0, 10};
  Eigen::Vector3f point = payload.view_pos;
  Eigen::Vector3f normal = payload.normal.normalized();
  Eigen::Vector3f result_color = {0, 0, 0};

  for (auto& light : lights) {
    Eigen::Vector3f l = (light.position - point).normalized();
    Eigen::Vector3f v = (eye_pos - point).normalized();
    Eigen::Vector3f h = (l + v).normalized();
    float r2 = (light.position - point).squaredNorm();
    Eigen::Vector3f arriving = light.intensity / r2;
    Eigen::Vector3f diffuse = kd.cwiseProduct(arriving) * std::max(0.0f, normal.dot(l));
    Eigen::Vector3f specular = ks.cwiseProduct(arriving) * std::pow(std::max(0.0f, normal.dot(h)), p);
    result_color += ka.cwiseProduct(amb_light_intensity);
    result_color += diffuse + specular;
  }
  return result_color * 255.f;
}
