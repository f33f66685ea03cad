#include "line.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace rst {

bool clip_segment(Eigen::Vector2f& a, Eigen::Vector2f& b, int width, int height) {
  if (!a.allFinite() || !b.allFinite()) return false;
  const Eigen::Vector2f d = b - a;
  float t0 = 0.0f, t1 = 1.0f;
  // Each boundary as p * t <= q.
  const float p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const float q[4] = {a.x(), width - a.x(), a.y(), height - a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0f) {
      if (q[i] < 0.0f) return false;
      continue;
    }
    const float t = q[i] / p[i];
    if (p[i] < 0.0f)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const Eigen::Vector2f start = a;
  a = start + t0 * d;
  b = start + t1 * d;
  return true;
}

void draw_line(Eigen::Vector2f a, Eigen::Vector2f b, int width, int height,
               const std::function<void(int, int)>& plot) {
  if (!clip_segment(a, b, width, height)) return;
  // A point on the right or top border of the image belongs to the last column or row.
  auto pixel = [](float v, int size) { return std::clamp(static_cast<int>(std::floor(v)), 0, size - 1); };
  int x0 = pixel(a.x(), width), y0 = pixel(a.y(), height);
  const int x1 = pixel(b.x(), width), y1 = pixel(b.y(), height);
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  while (true) {
    plot(x0, y0);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

}  // namespace rst
