#include <cmath>

#include "a1.h"

// A1T2 as OpenGL's gluPerspective writes it, from an OpenGL tutorial.
Eigen::Matrix4f get_projection_matrix(float eye_fov, float aspect_ratio, float zNear, float zFar) {
  const float f = 1.0f / std::tan(eye_fov * float(M_PI) / 360.0f);
  Eigen::Matrix4f projection;
  projection << f / aspect_ratio, 0, 0, 0,
                0, f, 0, 0,
                0, 0, (zFar + zNear) / (zNear - zFar), 2 * zFar * zNear / (zNear - zFar),
                0, 0, -1, 0;
  return projection;
}
