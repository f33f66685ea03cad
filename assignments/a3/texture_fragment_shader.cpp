#include <algorithm>
#include <cmath>

#include "a3.h"

// A3T3: texture_fragment_shader (the texture as the diffuse colour)
//
// The same Blinn-Phong model as A3T2, with kd taken from the texture instead of payload.color:
//   kd = payload.texture->getColor(u, v) / 255, (u, v) = payload.tex_coords;
// when payload.texture is nullptr, kd = payload.color. payload.normal arrives unit length (A3T1). getColor is defined for every u, v
// (docs/students/conventions.md: v = 0 at the bottom of the image, clamp-to-edge). Returns RGB 0..255.
// (You may call phong_fragment_shader with a payload whose colour is the texture's.)
Eigen::Vector3f texture_fragment_shader(const fragment_shader_payload& payload) {
  // TODO A3T3: look the colour up in the texture, then light it. For now: the surface colour.
  return payload.color * 255.0f;
}
