#include <Eigen/Dense>

#include "a2.h"

// A2T1 with Eigen's Vector2d: the three 2D cross products, made positive inside for either
// winding, and the top-left rule as a per-edge choice between >= 0 and > 0.
bool insideTriangle(float x, float y, const Eigen::Vector3f* v) {
  const Eigen::Vector2d p(x, y);
  Eigen::Vector2d corner[3];
  for (int i = 0; i < 3; ++i) corner[i] = Eigen::Vector2d(v[i].x(), v[i].y());
  auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  const double twice_area = cross(corner[1] - corner[0], corner[2] - corner[0]);
  if (twice_area == 0 || twice_area != twice_area) return false;
  const double winding = twice_area > 0 ? 1 : -1;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d edge = winding * (corner[(i + 1) % 3] - corner[i]);  // as in counter-clockwise order
    const double side = winding * cross(corner[(i + 1) % 3] - corner[i], p - corner[i]);
    // Counter-clockwise with +y up: a left edge points down, a top edge points left.
    const bool top_or_left = edge.y() < 0 || (edge.y() == 0 && edge.x() < 0);
    if (top_or_left ? side < 0 : side <= 0) return false;
  }
  return true;
}
