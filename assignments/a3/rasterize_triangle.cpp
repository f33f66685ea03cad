#include <algorithm>
#include <cmath>

#include "a2.h"
#include "a3.h"
#include "barycentric.h"
#include "perspective_interpolation.h"
#include "rasterizer.h"

// A3T1: rst::rasterizer::rasterize_triangle (with view positions): shaded triangles
//
// Fills one triangle t, already in screen space (t.v[i] = (x, y, depth), t.w[i] = its clip-space
// w; docs/students/conventions.md), with the depth test as in A2T2, and colours each covered pixel with
// the fragment shader:
//   1. bounding box clamped to the image; for each pixel, test its centre (x + 0.5, y + 0.5)
//      with insideTriangle (A2T1);
//   2. auto [alpha, beta, gamma] = computeBarycentric2D(x + 0.5, y + 0.5, t.v); the depth is the
//      plain weighted sum of t.v[i].z() (depth is affine in screen space); z-buffer: smaller is
//      closer, compare with depth_buf[get_index(x, y)];
//   3. for a pixel that passes, interpolate the attributes PERSPECTIVE-CORRECTLY: colour
//      (t.color[i], RGB 0..1), normal (t.normal[i]), texture coordinates (t.tex_coords[i]) and
//      view position (view_pos[i]). Screen-space weights are not the surface's weights: an
//      attribute A is interpolated as
//        (alpha A0 / w0 + beta A1 / w1 + gamma A2 / w2) / (alpha / w0 + beta / w1 + gamma / w2)
//      with wi = t.w[i] (framework/course/perspective_interpolation.h does exactly this);
//   4. build the payload and shade, with the interpolated normal normalised (the shaders'
//      contract: payload.normal arrives unit length, as the course's rasterizer gives it):
//        fragment_shader_payload payload(color, normal.normalized(), tex_coords,
//                                        texture ? &*texture : nullptr);
//        payload.view_pos = view_position;
//        set_pixel(Eigen::Vector3f(x, y, depth), fragment_shader(payload));
//
// Members you can use: width, height, depth_buf, get_index(x, y), set_pixel(point, colour),
// fragment_shader, texture (a std::optional<Texture>).
void rst::rasterizer::rasterize_triangle(const Triangle& t, const std::array<Eigen::Vector3f, 3>& view_pos) {
  // TODO A3T1: coverage and depth as in A2T2, perspective-correct attributes, the fragment shader.
}
