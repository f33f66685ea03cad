#pragma once

#include <Eigen/Core>
#include <functional>

#include "texture.h"

// Assignment 3's programmable stages, with the course's names (docs/students/conventions.md).
//
// A fragment shader receives, for one pixel, the attributes interpolated by rasterize_triangle
// (A3T1) and returns the pixel's colour, RGB 0..255:
//   view_pos   the surface point in view space (the camera at the origin, looking down -z);
//   color      the surface colour, RGB 0..1;
//   normal     the surface normal in view space (interpolated, then normalised);
//   tex_coords (u, v), v = 0 at the bottom of the texture;
//   texture    the rasterizer's texture (set_texture), nullptr when it has none.
// Shading happens in view space: lights and the eye must be given there too.
struct fragment_shader_payload {
  fragment_shader_payload() = default;
  fragment_shader_payload(const Eigen::Vector3f& col, const Eigen::Vector3f& nor, const Eigen::Vector2f& tc,
                          const Texture* tex)
      : color(col), normal(nor), tex_coords(tc), texture(tex) {}

  Eigen::Vector3f view_pos = Eigen::Vector3f::Zero();
  Eigen::Vector3f color = Eigen::Vector3f::Zero();
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  Eigen::Vector2f tex_coords = Eigen::Vector2f::Zero();
  const Texture* texture = nullptr;
};

// A vertex shader receives a vertex's model-space position and returns it, possibly moved; the
// default is the identity.
struct vertex_shader_payload {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
};

using fragment_shader_function = std::function<Eigen::Vector3f(const fragment_shader_payload&)>;
using vertex_shader_function = std::function<Eigen::Vector3f(const vertex_shader_payload&)>;

// The course's given shader: the normal as a colour, (normal.normalized() + 1) / 2 * 255, so
// +x is red, +y green, +z (towards the camera) blue.
Eigen::Vector3f normal_fragment_shader(const fragment_shader_payload& payload);

// The course's given vertex shader: the position unchanged.
Eigen::Vector3f vertex_shader(const vertex_shader_payload& payload);
