#include <algorithm>
#include <cmath>

#include "a3.h"

// A3T2 written from the course's skeleton (its names: ka, kd, ks, amb_light_intensity, the light
// loop, result_color), with the classic mistake "half vector not made unit
// length": h = l + v with l and v unit vectors, so n.h goes up to 2 and pow(n.h, p) explodes.
Eigen::Vector3f phong_fragment_shader(const fragment_shader_payload& payload) {
  using namespace a3_shading;
  Eigen::Vector3f kd = payload.color;
  Eigen::Vector3f point = payload.view_pos;
  Eigen::Vector3f normal = payload.normal.normalized();
  Eigen::Vector3f result_color = {0, 0, 0};
  result_color += ka.cwiseProduct(amb_light_intensity);
  for (auto& light : lights) {
    Eigen::Vector3f l = (light.position - point).normalized();
    Eigen::Vector3f v = (eye_pos - point).normalized();
    Eigen::Vector3f h = l + v;  // the mistake: not (l + v).normalized()
    float r2 = (light.position - point).squaredNorm();
    Eigen::Vector3f arriving = light.intensity / r2;
    Eigen::Vector3f diffuse = kd.cwiseProduct(arriving) * std::max(0.0f, normal.dot(l));
    Eigen::Vector3f specular = ks.cwiseProduct(arriving) * std::pow(std::max(0.0f, normal.dot(h)), p);

    result_color += diffuse + specular;
  }
  return result_color * 255.f;
}
