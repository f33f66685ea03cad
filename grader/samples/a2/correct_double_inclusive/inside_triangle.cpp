#include "a2.h"

// A2T1 with edge functions in double: each edge's function, signed by the triangle's winding so
// that inside is positive for both windings, and a point on an edge counted as inside (>= 0).
// Zero area (or NaN coordinates): nothing is inside.
bool insideTriangle(float x, float y, const Eigen::Vector3f* v) {
  auto edge = [](double ax, double ay, double bx, double by, double px, double py) {
    return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
  };
  const double x0 = v[0].x(), y0 = v[0].y(), x1 = v[1].x(), y1 = v[1].y(), x2 = v[2].x(), y2 = v[2].y();
  const double area = edge(x0, y0, x1, y1, x2, y2);
  if (!(area > 0 || area < 0)) return false;
  const double sign = area > 0 ? 1.0 : -1.0;
  const double e0 = sign * edge(x0, y0, x1, y1, x, y);
  const double e1 = sign * edge(x1, y1, x2, y2, x, y);
  const double e2 = sign * edge(x2, y2, x0, y0, x, y);
  return e0 >= 0 && e1 >= 0 && e2 >= 0;
}
