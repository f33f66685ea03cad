#include "a1.h"

// A1T2: get_projection_matrix
//
// Returns the lecture's perspective projection M_persp = M_ortho * M_persp->ortho for a camera at
// the origin looking down -z with +y up.
//   eye_fov       vertical field of view in DEGREES, in (0, 180)
//   aspect_ratio  width / height of the image, > 0
//   zNear, zFar   POSITIVE distances from the camera to the near and far planes, 0 < zNear < zFar
//                 (the course calls get_projection_matrix(45, 1, 0.1, 50))
//
// The planes sit at z = n and z = f with n = -zNear and f = -zFar (negative: the camera looks
// down -z). Use those negative n, f in the lecture's matrices:
//
//   M_persp->ortho = | n 0  0    0  |     squeezes the frustum into a box; its last row
//                    | 0 n  0    0  |     (0 0 1 0) makes w = z
//                    | 0 0 n+f  -nf |
//                    | 0 0  1    0  |
//
//   M_ortho maps the box [l, r] x [b, t] x [f, n] to [-1, 1]^3:
//     t = tan(eye_fov / 2) * |n|, r = aspect_ratio * t, l = -r, b = -t.
//
// After the divide the near plane is at NDC z = +1 and the far plane at -1 (docs/students/conventions.md).
// Pitfall: putting the positive zNear, zFar into the matrix as n and f turns the image upside
// down (x and y flip sign), which is the classic A1 mistake.
Eigen::Matrix4f get_projection_matrix(float eye_fov, float aspect_ratio, float zNear, float zFar) {
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();
  // TODO A1T2: build M_persp->ortho and M_ortho and return their product.
  return projection;
}
