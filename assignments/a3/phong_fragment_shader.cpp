#include <algorithm>
#include <cmath>

#include "a3.h"

// A3T2: phong_fragment_shader (Blinn-Phong reflection)
//
// Returns the colour (RGB 0..255) of the surface point payload.view_pos with normal
// payload.normal, both in view space, lit by a3_shading::lights (view space) and seen from
// a3_shading::eye_pos (the view-space origin), with the lecture's Blinn-Phong model:
//   L = ka * Ia  +  sum over lights of [ kd * (I / r^2) * max(0, n.l) + ks * (I / r^2) * max(0, n.h)^p ]
// where, for each light,
//   l = unit vector from the point TO the light, r = the distance from the point to the light,
//   v = unit vector from the point to the eye, h = (l + v) / |l + v| (the half vector),
//   n = payload.normal, which arrives UNIT LENGTH (A3T1's rasterize_triangle normalises the
//       interpolated normal, as the course's rasterizer does; normalising it again does no harm).
// kd = payload.color (RGB 0..1); ka, ks, Ia = amb_light_intensity, p: a3_shading. The products
// are per channel (cwiseProduct). The ambient term is added ONCE, not once per light. Return
// L * 255.
Eigen::Vector3f phong_fragment_shader(const fragment_shader_payload& payload) {
  // TODO A3T2: ambient + diffuse + specular. For now: the surface colour, unlit.
  return payload.color * 255.0f;
}
