#include <algorithm>
#include <cmath>

#include "a2.h"
#include "barycentric.h"
#include "rasterizer.h"

// A2T2 as a scanline fill. For each row, the line y + 0.5 meets two edges of the triangle; the
// pixels whose centres lie in [left, right) between them are covered. Ties: a row on the
// triangle's top is in, on its bottom out (each edge counts on (lower y, upper y]), a centre on
// the left crossing in, on the right one out: two triangles sharing an edge never both take a
// pixel, and none is dropped. Depth: computeBarycentric2D at the centre, the plain weighted sum.
void rst::rasterizer::rasterize_triangle(const Triangle& t) {
  const double area = (double(t.v[1].x()) - t.v[0].x()) * (double(t.v[2].y()) - t.v[0].y()) -
                      (double(t.v[2].x()) - t.v[0].x()) * (double(t.v[1].y()) - t.v[0].y());
  if (!(area != 0) || area != area) return;
  const double lowest = std::min({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  const double highest = std::max({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  // Rows whose centre is in (lowest, highest].
  const int row_begin = int(std::clamp(std::floor(lowest - 0.5) + 1, 0.0, double(height)));
  const int row_end = int(std::clamp(std::floor(highest - 0.5), -1.0, double(height - 1)));

  for (int y = row_begin; y <= row_end; ++y) {
    const double yc = y + 0.5;
    double crossing[2];
    int found = 0;
    for (int i = 0; i < 3 && found < 2; ++i) {
      // The edge's end points ordered by y, so that both triangles of a shared edge compute the
      // same crossing bit for bit.
      Eigen::Vector3f a = t.v[i], b = t.v[(i + 1) % 3];
      if (a.y() == b.y()) continue;  // horizontal: the rows above and below decide
      if (b.y() < a.y()) std::swap(a, b);
      if (!(a.y() < yc && yc <= b.y())) continue;
      crossing[found++] = a.x() + (yc - a.y()) / (double(b.y()) - a.y()) * (double(b.x()) - a.x());
    }
    if (found < 2) continue;
    const double left = std::min(crossing[0], crossing[1]), right = std::max(crossing[0], crossing[1]);
    // Columns whose centre is in [left, right).
    const int col_begin = int(std::clamp(std::ceil(left - 0.5), 0.0, double(width)));
    const int col_end = int(std::clamp(std::ceil(right - 0.5) - 1, -1.0, double(width - 1)));
    for (int x = col_begin; x <= col_end; ++x) {
      const auto [alpha, beta, gamma] = computeBarycentric2D(x + 0.5f, y + 0.5f, t.v);
      const float depth = alpha * t.v[0].z() + beta * t.v[1].z() + gamma * t.v[2].z();
      float& stored = depth_buf[get_index(x, y)];
      if (depth < stored) {
        stored = depth;
        set_pixel(Eigen::Vector3f(x, y, depth), t.getColor());
      }
    }
  }
}
