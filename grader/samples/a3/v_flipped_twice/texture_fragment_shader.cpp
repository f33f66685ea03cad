#include "a3.h"

// A3T3 written from the course skeleton's texture shader (texture_color, getColor(u, v), then the
// lighting of A3T2), with the mistake "v flipped twice": the student flips v for the image's rows
// himself, getColor(u, 1 - v), but getColor already does, so the texture is read upside down.
Eigen::Vector3f texture_fragment_shader(const fragment_shader_payload& payload) {
  Eigen::Vector3f return_color = {0, 0, 0};
  if (payload.texture) {
    float u = payload.tex_coords.x(), v = payload.tex_coords.y();
    return_color = payload.texture->getColor(u, 1 - v);  // the mistake: getColor(u, v)
  } else {
    return_color = payload.color * 255.0f;
  }
  fragment_shader_payload lit = payload;
  lit.color = return_color / 255.0f;
  return phong_fragment_shader(lit);
}
