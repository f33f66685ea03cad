#include <algorithm>
#include <cmath>

#include "a2.h"
#include "rasterizer.h"

// A2T3 with depth from the triangle's plane: z = zx * x + zy * y + z0, solved once per triangle
// (depth is affine in screen space), then per pixel and per sample of pattern() insideTriangle,
// the plane's depth, the depth test and set_sample.
void rst::rasterizer::rasterize_triangle_msaa(const Triangle& t) {
  const double x0 = t.v[0].x(), y0 = t.v[0].y(), z0 = t.v[0].z();
  const double dx1 = t.v[1].x() - x0, dy1 = t.v[1].y() - y0, dz1 = t.v[1].z() - z0;
  const double dx2 = t.v[2].x() - x0, dy2 = t.v[2].y() - y0, dz2 = t.v[2].z() - z0;
  const double det = dx1 * dy2 - dx2 * dy1;
  if (!(det != 0) || det != det) return;
  const double zx = (dz1 * dy2 - dz2 * dy1) / det, zy = (dx1 * dz2 - dx2 * dz1) / det;

  const float min_x = std::min({t.v[0].x(), t.v[1].x(), t.v[2].x()}), max_x = std::max({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const float min_y = std::min({t.v[0].y(), t.v[1].y(), t.v[2].y()}), max_y = std::max({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  if (!(max_x >= 0 && max_y >= 0 && min_x < width && min_y < height)) return;
  const int xa = int(std::max(0.0f, std::floor(min_x))), xb = int(std::min(width - 1.0f, std::ceil(max_x)));
  const int ya = int(std::max(0.0f, std::floor(min_y))), yb = int(std::min(height - 1.0f, std::ceil(max_y)));

  for (int y = ya; y <= yb; ++y)
    for (int x = xa; x <= xb; ++x)
      for (int s = 0; s < pattern().count(); ++s) {
        const float sx = x + pattern().offsets[s].x(), sy = y + pattern().offsets[s].y();
        if (!insideTriangle(sx, sy, t.v)) continue;
        const float z = float(z0 + zx * (sx - x0) + zy * (sy - y0));
        if (z < sample_depth(x, y, s)) {
          sample_depth(x, y, s) = z;
          set_sample(x, y, s, t.getColor());
        }
      }
}
