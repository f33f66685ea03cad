#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "scene.h"

// Blinn-Phong reflection as the course's Assignment 3 evaluates it, in view space (the eye at the
// origin): ambient ka * 10, and for each point light of intensity I at squared distance r^2
//   kd * (I / r^2) * max(0, n.l) + ks * (I / r^2) * max(0, n.h)^shininess,  h = (l + v) / |l + v|.
// The ambient term is added once (the course's shader adds it once per light). Colours are 0..1
// inside; the result is scaled to 0..255 as the course's shaders return it.
namespace rst {

inline constexpr float ambient_intensity = 10;

// A light in view space.
struct view_light {
  Eigen::Vector3f position;
  Eigen::Vector3f intensity;
};

// kd is the material's kd times the surface colour (0..255) / 255.
inline Eigen::Vector3f blinn_phong(const material& m, const Eigen::Vector3f& surface_color,
                                   const std::vector<view_light>& lights, const Eigen::Vector3f& point,
                                   const Eigen::Vector3f& unit_normal) {
  const Eigen::Vector3f kd = m.kd.cwiseProduct(surface_color / 255.0f);
  const Eigen::Vector3f v = (-point).normalized();
  Eigen::Vector3f result = m.ka * ambient_intensity;
  for (const view_light& light : lights) {
    Eigen::Vector3f l = light.position - point;
    const float r2 = l.squaredNorm();
    l /= std::sqrt(r2);
    const Eigen::Vector3f h = (l + v).normalized();
    const Eigen::Vector3f received = light.intensity / r2;
    result += kd.cwiseProduct(received) * std::max(0.0f, unit_normal.dot(l));
    result += m.ks.cwiseProduct(received) * std::pow(std::max(0.0f, unit_normal.dot(h)), m.shininess);
  }
  return result * 255.0f;
}

}  // namespace rst
