#pragma once

#include <array>

// Perspective-correct interpolation of vertex attributes (colours, normals, texture coordinates)
// inside a screen-space triangle.
//
// The screen-space barycentric weights (alpha, beta, gamma) of framework/course/barycentric.h are affine
// in screen space. Depth after the divide is affine in screen space too, so it takes them as they
// are; an attribute A is affine in view space instead, and after the divide it is A / w that is
// affine in screen space (w: the vertex's clip-space w, Triangle::w, which for the lecture's
// matrix is the view-space z). So
//
//   A = (alpha A0 / w0 + beta A1 / w1 + gamma A2 / w2) / (alpha / w0 + beta / w1 + gamma / w2).
//
// The ratio does not change when every w changes sign, so the kit's negative w (in front of the
// camera) needs no special case. Example: half-way in screen space between w = 1 (A = 0) and
// w = 3 (A = 1) the attribute is 0.25, not 0.5: the far half of the span is squeezed on screen.
// The three w must be non-zero and of one sign, as they are after near-plane clipping.
namespace rst {

// The perspective-correct weights: they sum to 1, and A = a0 * A0 + a1 * A1 + a2 * A2.
// Computed in double and rounded once.
inline std::array<float, 3> perspective_weights(float alpha, float beta, float gamma, const float w[3]) {
  const double a = alpha / double(w[0]), b = beta / double(w[1]), c = gamma / double(w[2]);
  const double sum = a + b + c;
  return {float(a / sum), float(b / sum), float(c / sum)};
}

// A of any type with + and scalar *, e.g. Eigen::Vector3f, Eigen::Vector2f or float.
template <typename T>
T interpolate_perspective(float alpha, float beta, float gamma, const T& a0, const T& a1, const T& a2,
                          const float w[3]) {
  const std::array<float, 3> k = perspective_weights(alpha, beta, gamma, w);
  return k[0] * a0 + k[1] * a1 + k[2] * a2;
}

}  // namespace rst
