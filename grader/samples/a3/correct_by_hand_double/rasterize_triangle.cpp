#include <algorithm>
#include <cmath>

#include "a2.h"
#include "a3.h"
#include "rasterizer.h"

// A3T1 by hand in double: rows outer, a bounding box truncated by casts after clamping,
// insideTriangle at the pixel centre, screen-space weights from sub-triangle areas, and the
// perspective-correct weights written out: k_i = (w_i' / w_i) / sum_j (w_j' / w_j).
void rst::rasterizer::rasterize_triangle(const Triangle& t, const std::array<Eigen::Vector3f, 3>& view_pos) {
  const double ax = t.v[0].x(), ay = t.v[0].y(), bx = t.v[1].x(), by = t.v[1].y(), cx = t.v[2].x(), cy = t.v[2].y();
  const double area = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
  if (!(std::abs(area) > 0)) return;
  const double left = std::max(0.0, std::min({ax, bx, cx})), right = std::min(width - 1.0, std::max({ax, bx, cx}));
  const double bottom = std::max(0.0, std::min({ay, by, cy})), top = std::min(height - 1.0, std::max({ay, by, cy}));
  if (left > right || bottom > top) return;
  const Texture* tex = texture ? &*texture : nullptr;

  for (int y = int(bottom); y <= int(top); ++y)
    for (int x = int(left); x <= int(right); ++x) {
      const double px = x + 0.5, py = y + 0.5;
      if (!insideTriangle(float(px), float(py), t.v)) continue;
      const double l0 = ((bx - px) * (cy - py) - (cx - px) * (by - py)) / area;
      const double l1 = ((cx - px) * (ay - py) - (ax - px) * (cy - py)) / area;
      const double l2 = 1.0 - l0 - l1;
      const float depth = float(l0 * t.v[0].z() + l1 * t.v[1].z() + l2 * t.v[2].z());
      const int index = get_index(x, y);
      if (!(depth < depth_buf[index])) continue;
      depth_buf[index] = depth;

      const double q0 = l0 / t.w[0], q1 = l1 / t.w[1], q2 = l2 / t.w[2];
      const double total = q0 + q1 + q2;
      const double k[3] = {q0 / total, q1 / total, q2 / total};
      Eigen::Vector3d colour = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero(), point = Eigen::Vector3d::Zero();
      Eigen::Vector2d uv = Eigen::Vector2d::Zero();
      for (int i = 0; i < 3; ++i) {
        colour += k[i] * t.color[i].cast<double>();
        normal += k[i] * t.normal[i].cast<double>();
        uv += k[i] * t.tex_coords[i].cast<double>();
        point += k[i] * view_pos[i].cast<double>();
      }
      fragment_shader_payload payload(colour.cast<float>(), normal.normalized().cast<float>(), uv.cast<float>(), tex);
      payload.view_pos = point.cast<float>();
      set_pixel(Eigen::Vector3f(float(x), float(y), depth), fragment_shader(payload));
    }
}
