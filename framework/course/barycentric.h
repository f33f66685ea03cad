#pragma once

#include <Eigen/Core>
#include <tuple>

// The course's helper: barycentric coordinates (alpha, beta, gamma) of the point (x, y) in the
// screen-space triangle v[0], v[1], v[2] (z ignored), computed in double precision.
// alpha + beta + gamma = 1; all three are in [0, 1] exactly when the point is inside.
// A degenerate (zero-area) triangle gives (NaN, NaN, NaN).
inline std::tuple<float, float, float> computeBarycentric2D(float x, float y, const Eigen::Vector3f* v) {
  const double x0 = v[0].x(), y0 = v[0].y(), x1 = v[1].x(), y1 = v[1].y(), x2 = v[2].x(), y2 = v[2].y();
  const double area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
  const double alpha = ((x1 - x) * (y2 - y) - (x2 - x) * (y1 - y)) / area;
  const double beta = ((x2 - x) * (y0 - y) - (x0 - x) * (y2 - y)) / area;
  return {float(alpha), float(beta), float(1.0 - alpha - beta)};
}
