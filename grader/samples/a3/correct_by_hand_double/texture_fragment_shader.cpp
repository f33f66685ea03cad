#include "a3.h"

// A3T3: a copy of the payload whose colour is the texel's (0..1), lit by A3T2.
Eigen::Vector3f texture_fragment_shader(const fragment_shader_payload& payload) {
  fragment_shader_payload lit = payload;
  if (payload.texture != nullptr) lit.color = payload.texture->getColor(payload.tex_coords[0], payload.tex_coords[1]) / 255.0f;
  return phong_fragment_shader(lit);
}
