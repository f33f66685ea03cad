#pragma once

// The classic Blinn-Phong mistakes and the course skeleton's conventions (docs/instructors/grader.md),
// as the A3 driver computes them for the grader's mistake models: the lecture's formula
// (assignments/a3/phong_fragment_shader.cpp), or a shader of A3T3-A3T5 built on it, with one step
// done wrong or done the course skeleton's way. Only the reference driver runs them, on a model's
// input.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

#include "a3.h"
#include "driver_io.h"

namespace driver {

// The mistakes of the lighting, in any shader that lights (A3T2, A3T3, A3T5):
// "missing_normalisation":    n, l, v and h used as they come (n interpolated, l = light - point,
//                             v = eye - point, h = l + v), none made unit length;
// "half_vector_wrong":        h from the view direction pointing away from the eye, h = unit(l - v);
// "half_vector_unnormalised": h = l + v, l and v unit vectors, h not;
// "specular_unclamped":       the specular term pow(n.h, p) without max(0, .);
// "no_distance_falloff":      the light arriving is its intensity, not intensity / r^2;
// "ambient_per_light":        the ambient term added inside the light loop, once per light (the
//                             course skeleton's loop);
// "course_eye_position":      the eye at the course skeleton's (0, 0, 10) against view-space points;
// "course_lighting":          both of the last two, as a shader written from the skeleton has them.
inline bool is_lighting_mistake(const std::string& mistake) {
  static const char* const known[] = {"missing_normalisation", "half_vector_wrong",   "half_vector_unnormalised",
                                      "specular_unclamped",    "no_distance_falloff", "ambient_per_light",
                                      "course_eye_position",   "course_lighting"};
  return std::find(std::begin(known), std::end(known), mistake) != std::end(known);
}

inline Eigen::Vector3f blinn_phong_mistake(const fragment_shader_payload& payload, const std::string& mistake) {
  using namespace a3_shading;
  const bool raw = mistake == "missing_normalisation";
  auto unit = [raw](const Eigen::Vector3f& x) -> Eigen::Vector3f { return raw ? x : x.normalized(); };
  const bool course = mistake == "course_lighting";
  const bool ambient_in_loop = course || mistake == "ambient_per_light";
  const Eigen::Vector3f eye = course || mistake == "course_eye_position" ? Eigen::Vector3f(0, 0, 10) : eye_pos;
  const Eigen::Vector3f n = unit(payload.normal);
  const Eigen::Vector3f v = unit(eye - payload.view_pos);
  const Eigen::Vector3f ambient = ka.cwiseProduct(amb_light_intensity);
  Eigen::Vector3f result = ambient_in_loop ? Eigen::Vector3f::Zero() : ambient;
  for (const light& source : lights) {
    const Eigen::Vector3f to_light = source.position - payload.view_pos;
    const Eigen::Vector3f l = unit(to_light);
    const Eigen::Vector3f h = mistake == "half_vector_wrong"          ? Eigen::Vector3f((l - v).normalized())
                              : mistake == "half_vector_unnormalised" ? Eigen::Vector3f(l + v)
                                                                      : unit(l + v);
    const Eigen::Vector3f arriving =
        mistake == "no_distance_falloff" ? source.intensity : Eigen::Vector3f(source.intensity / to_light.squaredNorm());
    if (ambient_in_loop) result += ambient;
    const float specular =
        mistake == "specular_unclamped" ? std::pow(n.dot(h), p) : std::pow(std::max(0.0f, n.dot(h)), p);
    result += payload.color.cwiseProduct(arriving) * std::max(0.0f, n.dot(l));
    result += ks.cwiseProduct(arriving) * specular;
  }
  return result * 255.0f;
}

// The course skeleton's bump mapping: its tangent t = (x y / sqrt(x^2 + z^2), sqrt(x^2 + z^2),
// z y / sqrt(x^2 + z^2)) from the normal's components, b = n x t, the same slopes dU and dV.
inline Eigen::Vector3f course_bump_normal(const fragment_shader_payload& payload) {
  using namespace a3_shading;
  const Eigen::Vector3f n = payload.normal.normalized();
  if (!payload.texture) return n;
  const float x = n.x(), y = n.y(), z = n.z(), r = std::sqrt(x * x + z * z);
  const Eigen::Vector3f t(x * y / r, r, z * y / r);
  const Eigen::Vector3f b = n.cross(t);
  Eigen::Matrix3f tbn;
  tbn << t, b, n;
  const Texture& map = *payload.texture;
  const float u = payload.tex_coords.x(), v = payload.tex_coords.y();
  const float here = height(map, u, v);
  const float dU = kh * kn * (height(map, u + 1.0f / map.width, v) - here);
  const float dV = kh * kn * (height(map, u, v + 1.0f / map.height) - here);
  return (tbn * Eigen::Vector3f(-dU, -dV, 1)).normalized();
}

// A shader of A3 (its name) with the mistake: the lighting mistakes in the shaders that light,
// and in the height-map shaders the course skeleton's conventions:
// "course_tangent":             bump_normal with the course skeleton's tangent (A3T4, A3T5);
// "course_displacement_height": the point moved by kn * n * h, without the kit's / 255 (A3T5).
inline Eigen::Vector3f shader_with_mistake(const std::string& shader, const fragment_shader_payload& payload,
                                           const std::string& mistake) {
  using namespace a3_shading;
  const bool lighting = is_lighting_mistake(mistake);
  if (shader == "phong_fragment_shader" && lighting) return blinn_phong_mistake(payload, mistake);
  if (shader == "texture_fragment_shader" && lighting) {
    fragment_shader_payload textured = payload;
    if (payload.texture)
      textured.color = payload.texture->getColor(payload.tex_coords.x(), payload.tex_coords.y()) / 255.0f;
    return blinn_phong_mistake(textured, mistake);
  }
  if (shader == "bump_fragment_shader" && mistake == "course_tangent") {
    fragment_shader_payload bumped = payload;
    bumped.normal = course_bump_normal(payload);
    return normal_fragment_shader(bumped);
  }
  if (shader == "displacement_fragment_shader" &&
      (lighting || mistake == "course_tangent" || mistake == "course_displacement_height")) {
    if (!payload.texture) return lighting ? blinn_phong_mistake(payload, mistake) : phong_fragment_shader(payload);
    fragment_shader_payload moved = payload;
    const float h = height(*payload.texture, payload.tex_coords.x(), payload.tex_coords.y());
    const float scale = mistake == "course_displacement_height" ? 1.0f : 1.0f / 255.0f;
    moved.view_pos = payload.view_pos + kn * h * scale * payload.normal.normalized();
    moved.normal = mistake == "course_tangent" ? course_bump_normal(payload) : bump_normal(payload);
    return lighting ? blinn_phong_mistake(moved, mistake) : phong_fragment_shader(moved);
  }
  throw input_error("no mistake \"" + mistake + "\" of " + shader);
}

}  // namespace driver
