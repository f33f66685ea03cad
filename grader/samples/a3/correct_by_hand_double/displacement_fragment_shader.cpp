#include "a3.h"

// A3T5: the payload's point moved along its unit normal by kn * height / 255 and its normal
// bent (A3T4), then shaded by A3T2.
Eigen::Vector3f displacement_fragment_shader(const fragment_shader_payload& payload) {
  fragment_shader_payload moved = payload;
  if (payload.texture != nullptr) {
    const float height = a3_shading::height(*payload.texture, payload.tex_coords[0], payload.tex_coords[1]);
    const Eigen::Vector3f unit_normal = payload.normal / payload.normal.norm();
    moved.view_pos += unit_normal * (a3_shading::kn * height / 255.0f);
    moved.normal = bump_normal(payload);
  }
  return phong_fragment_shader(moved);
}
