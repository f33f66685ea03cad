#pragma once

#include <Eigen/Core>

namespace rst {

// The lecture's viewport transform, [-1, 1]^2 to [0, width] x [0, height], and the depth mapping
// of docs/students/conventions.md: NDC z = +1 (the near plane, for the lecture's matrix with n = -zNear)
// becomes depth 0 and NDC z = -1 (far) becomes 1, so that smaller depth is closer, as in the
// z-buffer lecture. (The course skeleton maps z to z * (f - n) / 2 + (f + n) / 2, which puts the
// near plane at the far end: the nearer triangle loses the depth test.)
inline Eigen::Vector3f viewport(const Eigen::Vector3f& ndc, int width, int height) {
  return {0.5f * width * (ndc.x() + 1.0f), 0.5f * height * (ndc.y() + 1.0f), 0.5f * (1.0f - ndc.z())};
}

}  // namespace rst
