#pragma once

// The classic Blinn-Phong mistakes (docs/instructors/grader.md), as the A3 driver computes them for the
// grader's mistake models: the lecture's formula (assignments/a3/phong_fragment_shader.cpp) with
// one step done wrong. Only the reference driver runs them, on a model's input.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

#include "a3.h"
#include "driver_io.h"

namespace driver {

// "missing_normalisation":    n, l, v and h used as they come (n interpolated, l = light - point,
//                             v = eye - point, h = l + v), none made unit length;
// "half_vector_wrong":        h from the view direction pointing away from the eye, h = unit(l - v);
// "half_vector_unnormalised": h = l + v, l and v unit vectors, h not;
// "specular_unclamped":       the specular term pow(n.h, p) without max(0, .);
// "no_distance_falloff":      the light arriving is its intensity, not intensity / r^2;
// "ambient_per_light":        the ambient term added inside the light loop, once per light.
inline Eigen::Vector3f blinn_phong_mistake(const fragment_shader_payload& payload, const std::string& mistake) {
  using namespace a3_shading;
  static const char* const known[] = {"missing_normalisation", "half_vector_wrong",  "half_vector_unnormalised",
                                      "specular_unclamped",    "no_distance_falloff", "ambient_per_light"};
  if (std::find(std::begin(known), std::end(known), mistake) == std::end(known))
    throw input_error("no Blinn-Phong mistake \"" + mistake + "\"");
  const bool raw = mistake == "missing_normalisation";
  auto unit = [raw](const Eigen::Vector3f& x) -> Eigen::Vector3f { return raw ? x : x.normalized(); };
  const Eigen::Vector3f n = unit(payload.normal);
  const Eigen::Vector3f v = unit(eye_pos - payload.view_pos);
  const Eigen::Vector3f ambient = ka.cwiseProduct(amb_light_intensity);
  Eigen::Vector3f result = mistake == "ambient_per_light" ? Eigen::Vector3f::Zero() : ambient;
  for (const light& source : lights) {
    const Eigen::Vector3f to_light = source.position - payload.view_pos;
    const Eigen::Vector3f l = unit(to_light);
    const Eigen::Vector3f h = mistake == "half_vector_wrong"          ? Eigen::Vector3f((l - v).normalized())
                              : mistake == "half_vector_unnormalised" ? Eigen::Vector3f(l + v)
                                                                      : unit(l + v);
    const Eigen::Vector3f arriving =
        mistake == "no_distance_falloff" ? source.intensity : Eigen::Vector3f(source.intensity / to_light.squaredNorm());
    if (mistake == "ambient_per_light") result += ambient;
    const float specular =
        mistake == "specular_unclamped" ? std::pow(n.dot(h), p) : std::pow(std::max(0.0f, n.dot(h)), p);
    result += payload.color.cwiseProduct(arriving) * std::max(0.0f, n.dot(l));
    result += ks.cwiseProduct(arriving) * specular;
  }
  return result * 255.0f;
}

}  // namespace driver
