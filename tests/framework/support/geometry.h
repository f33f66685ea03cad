#pragma once

// Test oracles written independently of the rasterizer: where a pixel centre lies with respect to a
// convex polygon in screen space, computed in double precision.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace kit_test {

// Signed distance in pixels from p to the boundary of the convex polygon (either orientation):
// positive inside, negative outside (for points outside, the most violated edge's distance).
// Pixels whose centre is within a small margin of an edge are ambiguous and left out of exact checks.
inline double signed_margin(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  const size_t n = polygon.size();
  double area = 0;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    area += a.x() * b.y() - b.x() * a.y();
  }
  const double orientation = area >= 0 ? 1.0 : -1.0;
  double margin = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    const Eigen::Vector2d e = b - a;
    const double cross = e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x());
    margin = std::min(margin, orientation * cross / e.norm());
  }
  return margin;
}

// The pinhole projection of a view-space point for a camera with vertical field of view fov_deg
// and the given aspect ratio, to screen pixels (+y up): what the lecture's matrix and the viewport
// do to x and y, written directly.
inline Eigen::Vector2d project_to_screen(const Eigen::Vector3d& view, double fov_deg, double aspect, int width,
                                         int height) {
  const double cot = 1.0 / std::tan(fov_deg * M_PI / 360.0);
  const double x_ndc = view.x() * cot / aspect / -view.z();
  const double y_ndc = view.y() * cot / -view.z();
  return {0.5 * width * (x_ndc + 1), 0.5 * height * (y_ndc + 1)};
}

}  // namespace kit_test
