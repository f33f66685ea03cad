#include <Eigen/Dense>

#include "a2.h"

// A2T1, a correct submission written differently from the reference: the vertices are put into
// counter-clockwise order first, then each edge function is checked with the top-left rule.
namespace {

struct point {
  double x, y;
};

// > 0 when p is left of a -> b.
double edge(point a, point b, point p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); }

// With +y up and counter-clockwise order: a left edge runs down, a top edge runs left.
bool top_left(point a, point b) { return (b.y < a.y) || (b.y == a.y && b.x < a.x); }

}  // namespace

bool insideTriangle(float x, float y, const Eigen::Vector3f* v) {
  point a{v[0].x(), v[0].y()}, b{v[1].x(), v[1].y()}, c{v[2].x(), v[2].y()};
  const double area = edge(a, b, c);
  if (!(area != 0.0)) return false;  // zero area (or NaN): no point inside
  if (area < 0) std::swap(b, c);     // now counter-clockwise
  const point p{x, y};
  const point corners[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) {
    const point from = corners[i], to = corners[(i + 1) % 3];
    const double w = edge(from, to, p);
    if (w < 0 || (w == 0 && !top_left(from, to))) return false;
  }
  return true;
}
