#include <algorithm>
#include <cmath>

#include "a3.h"

// A3T5: displacement_fragment_shader (displacement mapping, shaded)
//
// Moves the surface point along its unit normal by the height map and shades the moved point:
//   n = normalize(payload.normal) (it arrives unit length from A3T1; normalising does no harm);
//   point = payload.view_pos + kn * n * height(u, v) / 255   (a3_shading::height, the
//                                                 texture at payload.tex_coords);
//   normal = bump_normal(payload)                     (A3T4: the slope of the same height map);
// then the Blinn-Phong model of A3T2 at that point with that normal and kd = payload.color.
// Without a texture it is phong_fragment_shader(payload). Returns RGB 0..255.
// (The point moves in the shading only: the triangle's pixels stay where they are.)
Eigen::Vector3f displacement_fragment_shader(const fragment_shader_payload& payload) {
  // TODO A3T5: move the point, bend the normal, shade. For now: the surface colour, unlit.
  return payload.color * 255.0f;
}
