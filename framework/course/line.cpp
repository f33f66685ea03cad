#include "line.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace rst {

namespace {

// Liang-Barsky against [0, max_x] x [0, max_y].
bool clip_to_box(Eigen::Vector2f& a, Eigen::Vector2f& b, float max_x, float max_y) {
  if (!a.allFinite() || !b.allFinite()) return false;
  const Eigen::Vector2f d = b - a;
  float t0 = 0.0f, t1 = 1.0f;
  // Each boundary as p * t <= q.
  const float p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const float q[4] = {a.x(), max_x - a.x(), a.y(), max_y - a.y()};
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

}  // namespace

bool clip_segment(Eigen::Vector2f& a, Eigen::Vector2f& b, int width, int height) {
  return clip_to_box(a, b, float(width), float(height));
}

void draw_line(Eigen::Vector2f a, Eigen::Vector2f b, int width, int height,
               const std::function<void(int, int)>& plot) {
  // The same pixels whichever way the segment is given (a wireframe draws a shared edge once from
  // each side): always walk from the lower end, or the left one on a horizontal line.
  if (a.y() > b.y() || (a.y() == b.y() && a.x() > b.x())) std::swap(a, b);
  // Clip to the half-open image [0, width) x [0, height): the largest float below the border, so
  // that a line leaving through the right or top border ends in the last column or row with its
  // other coordinate computed along the line, not clamped on its own.
  if (!clip_to_box(a, b, std::nextafter(float(width), 0.0f), std::nextafter(float(height), 0.0f))) return;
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
