#pragma once

// The classic projection mistakes of A1T2, as changes to the right matrix: shared by the A1
// driver (which draws a scene with one, from the reference's get_projection_matrix) and the
// grader's evaluation (which computes a call's matrix with one, from the lecture's formula).
//   "fov_not_halved":     t = tan(eye_fov) |n|, the whole angle instead of half of it;
//   "aspect_inverted":    r = t / aspect instead of aspect * t;
//   "projection_negated": the right matrix times -1 (last row (0 0 -1 0));
//   "z_row_flipped":      its z row negated: near maps to NDC z = -1 and far to +1;
//   "opengl_projection":  OpenGL's matrix (gluPerspective), both of the last two at once.
#include <array>
#include <string>

namespace driver {

inline constexpr std::array<const char*, 5> projection_mistake_ids{
    "fov_not_halved", "aspect_inverted", "projection_negated", "z_row_flipped", "opengl_projection"};

inline bool is_projection_mistake(const std::string& id) {
  for (const char* known : projection_mistake_ids) {
    if (id == known) return true;
  }
  return false;
}

// projection(fov, aspect, zNear, zFar) gives the right matrix; returns it with the mistake `id`.
template <class Projection>
auto projection_with_mistake(const std::string& id, const Projection& projection, double fov, double aspect,
                             double z_near, double z_far) {
  if (id == "fov_not_halved") return projection(2 * fov, aspect, z_near, z_far);
  if (id == "aspect_inverted") return projection(fov, 1 / aspect, z_near, z_far);
  auto p = projection(fov, aspect, z_near, z_far);
  if (id == "projection_negated") p = -p;
  if (id == "z_row_flipped") p.row(2) = -p.row(2);
  if (id == "opengl_projection") {
    p = -p;
    p.row(2) = -p.row(2);
  }
  return p;
}

}  // namespace driver
