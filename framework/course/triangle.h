#pragma once

#include <Eigen/Core>
#include <array>

// A triangle after the vertex stage, in screen space (see docs/students/conventions.md):
//   v[i]      = (x, y, depth): x, y in pixels with +y up, depth in [0, 1], smaller is closer;
//   w[i]      = the vertex's clip-space w (for the lecture's matrix, its view-space z), kept for
//               perspective-correct interpolation; 1 for triangles given directly in screen space;
//   color[i]  = RGB in [0, 1] (setColor takes 0..255, getColor returns 0..255, as in the course);
//   normal[i], tex_coords[i], view_pos[i] = per-vertex attributes for shading.
// Setters validate their input and throw std::invalid_argument naming what is wrong.
class Triangle {
public:
  Eigen::Vector3f v[3];
  float w[3];
  Eigen::Vector3f color[3];
  Eigen::Vector2f tex_coords[3];
  Eigen::Vector3f normal[3];
  Eigen::Vector3f view_pos[3];

  Triangle();

  Eigen::Vector3f a() const { return v[0]; }
  Eigen::Vector3f b() const { return v[1]; }
  Eigen::Vector3f c() const { return v[2]; }

  void setVertex(int ind, const Eigen::Vector3f& ver);
  void setW(int ind, float clip_w);
  void setNormal(int ind, const Eigen::Vector3f& n);
  void setColor(int ind, float r, float g, float b);
  void setTexCoord(int ind, float s, float t);
  void setViewPosition(int ind, const Eigen::Vector3f& p);

  // Colour of the first vertex in 0..255 (the course's flat colour).
  Eigen::Vector3f getColor() const { return color[0] * 255.0f; }

  // (x, y, depth, w) per vertex. Unlike the course skeleton, w is the real clip-space w, so the
  // perspective-correct interpolation hint is not a no-op.
  std::array<Eigen::Vector4f, 3> toVector4() const;
};
