#pragma once

// Assignment 3: shading and texture mapping. Declarations of the task files and the course's
// shading constants; the contract of each function is written above its stub.
// rasterize_triangle(t, view_pos) (A3T1) is a member of rst::rasterizer (framework/course/rasterizer.h);
// Texture::getColorBilinear (A3T6) is declared in framework/course/texture.h. normal_fragment_shader is
// given (framework/course/shader.h).

#include <Eigen/Dense>
#include <array>

#include "shader.h"

// A3T2 (phong_fragment_shader.cpp)
Eigen::Vector3f phong_fragment_shader(const fragment_shader_payload& payload);
// A3T3 (texture_fragment_shader.cpp)
Eigen::Vector3f texture_fragment_shader(const fragment_shader_payload& payload);
// A3T4 (bump_fragment_shader.cpp)
Eigen::Vector3f bump_fragment_shader(const fragment_shader_payload& payload);
// A3T4 (bump_fragment_shader.cpp): the normal bent by the height map's slope, unit length.
Eigen::Vector3f bump_normal(const fragment_shader_payload& payload);
// A3T5 (displacement_fragment_shader.cpp)
Eigen::Vector3f displacement_fragment_shader(const fragment_shader_payload& payload);

// The course's constants, in VIEW space, where payload.view_pos and payload.normal are: the
// camera is at the origin there (the world's eye (0, 0, 10) minus itself), and the two lights
// sit at the course's positions. Colours and coefficients per channel, RGB.
namespace a3_shading {

struct light {
  Eigen::Vector3f position;
  Eigen::Vector3f intensity;
};

inline const std::array<light, 2> lights{{{{20, 20, 20}, {500, 500, 500}}, {{-20, 20, 0}, {500, 500, 500}}}};
inline const Eigen::Vector3f amb_light_intensity{10, 10, 10};
inline const Eigen::Vector3f eye_pos{0, 0, 0};  // view space: the camera

inline const Eigen::Vector3f ka{0.005f, 0.005f, 0.005f};
inline const Eigen::Vector3f ks{0.7937f, 0.7937f, 0.7937f};
inline constexpr float p = 150;  // specular exponent

// Bump and displacement mapping: kh scales the height map's slope, kn the height.
inline constexpr float kh = 0.2f;
inline constexpr float kn = 0.1f;

// The height map's height at (u, v), as the course reads it: the length of the texel's RGB
// colour (0..255 per channel, so 0..441; a grey g gives sqrt(3) g). Bump mapping uses its slope
// as it is; displacement moves points by kn * height / 255 (at most 0.17 units), since the
// course's kn * height would move them by up to 44 units, past the camera.
inline float height(const Texture& height_map, float u, float v) { return height_map.getColor(u, v).norm(); }

}  // namespace a3_shading
