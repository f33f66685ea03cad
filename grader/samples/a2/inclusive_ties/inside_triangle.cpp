#include <Eigen/Dense>

#include "a2.h"

// A2T1 with the edge functions in double and a point exactly on an edge counted as inside (>= 0
// on every edge, or <= 0 for a clockwise triangle): a consistent inclusive rule, correct by the
// lectures, which teach no tie rule. A zero-area triangle contains nothing.
bool insideTriangle(float x, float y, const Eigen::Vector3f* v) {
  const double px = x, py = y;
  double e[3];
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3f& a = v[i];
    const Eigen::Vector3f& b = v[(i + 1) % 3];
    e[i] = (double(b.x()) - a.x()) * (py - a.y()) - (double(b.y()) - a.y()) * (px - a.x());
  }
  const double area = (double(v[1].x()) - v[0].x()) * (double(v[2].y()) - v[0].y()) -
                      (double(v[2].x()) - v[0].x()) * (double(v[1].y()) - v[0].y());
  if (area == 0) return false;
  if (area > 0) return e[0] >= 0 && e[1] >= 0 && e[2] >= 0;
  return e[0] <= 0 && e[1] <= 0 && e[2] <= 0;
}
