#include "a3.h"

// A3T5 written from the course skeleton's displacement_fragment_shader, following the skeleton's
// convention for the displacement: point += kn * normal * h(u, v), the height as the texel's
// length (up to 441), without the kit's / 255.
Eigen::Vector3f displacement_fragment_shader(const fragment_shader_payload& payload) {
  using namespace a3_shading;
  if (!payload.texture) return phong_fragment_shader(payload);
  Eigen::Vector3f normal = payload.normal.normalized();
  Eigen::Vector3f point = payload.view_pos;
  float u = payload.tex_coords.x(), v = payload.tex_coords.y();
  point += kn * normal * height(*payload.texture, u, v);  // the course's convention: no / 255
  fragment_shader_payload moved = payload;
  moved.view_pos = point;
  moved.normal = bump_normal(payload);
  return phong_fragment_shader(moved);
}
