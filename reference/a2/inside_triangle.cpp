#include "a2.h"

// A2T1 reference: edge functions in double precision with the top-left rule.
bool insideTriangle(float x, float y, const Eigen::Vector3f* v) {
  const double px = x, py = y;
  const double area = (double(v[1].x()) - v[0].x()) * (double(v[2].y()) - v[0].y()) -
                      (double(v[2].x()) - v[0].x()) * (double(v[1].y()) - v[0].y());
  if (area == 0.0 || !(area == area)) return false;
  const double orientation = area > 0 ? 1.0 : -1.0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3f& a = v[i];
    const Eigen::Vector3f& b = v[(i + 1) % 3];
    // Edge direction as seen in counter-clockwise order.
    const double dx = orientation * (double(b.x()) - a.x());
    const double dy = orientation * (double(b.y()) - a.y());
    const double e = orientation * ((double(b.x()) - a.x()) * (py - a.y()) - (double(b.y()) - a.y()) * (px - a.x()));
    if (e < 0) return false;
    // With +y up and counter-clockwise order, a left edge runs downwards and a top edge leftwards.
    const bool top_left = dy < 0 || (dy == 0 && dx < 0);
    if (e == 0 && !top_left) return false;
  }
  return true;
}
