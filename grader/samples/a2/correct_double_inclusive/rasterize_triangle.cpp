#include <algorithm>
#include <cmath>

#include "a2.h"
#include "rasterizer.h"

// A2T2 in double: the bounding box by casts (after clamping, so every value is >= 0 and a cast
// truncates like floor), rows outer, insideTriangle at the pixel centre, and the barycentric
// weights from the sub-triangle areas computed here in double.
void rst::rasterizer::rasterize_triangle(const Triangle& t) {
  const double ax = t.v[0].x(), ay = t.v[0].y(), bx = t.v[1].x(), by = t.v[1].y(), cx = t.v[2].x(), cy = t.v[2].y();
  const double area = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
  if (!(std::abs(area) > 0)) return;

  const double left = std::max(0.0, std::min({ax, bx, cx})), right = std::min(width - 1.0, std::max({ax, bx, cx}));
  const double bottom = std::max(0.0, std::min({ay, by, cy})), top = std::min(height - 1.0, std::max({ay, by, cy}));
  if (left > right || bottom > top) return;

  for (int y = int(bottom); y <= int(top); ++y) {
    for (int x = int(left); x <= int(right); ++x) {
      const double px = x + 0.5, py = y + 0.5;
      if (!insideTriangle(float(px), float(py), t.v)) continue;
      const double wa = ((bx - px) * (cy - py) - (cx - px) * (by - py)) / area;
      const double wb = ((cx - px) * (ay - py) - (ax - px) * (cy - py)) / area;
      const double wc = 1.0 - wa - wb;
      const double z = wa * t.v[0].z() + wb * t.v[1].z() + wc * t.v[2].z();
      const int i = get_index(x, y);
      if (z < depth_buf[i]) {
        depth_buf[i] = float(z);
        set_pixel(Eigen::Vector3f(float(x), float(y), float(z)), t.getColor());
      }
    }
  }
}
