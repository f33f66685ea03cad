#include <algorithm>
#include <cmath>

#include "a2.h"
#include "rasterizer.h"

// A2T3 with the classic mistake "MSAA black edges": per-triangle blending. Each pixel counts the
// samples the triangle covers, tests ONE depth (at the centre) and writes the triangle's colour
// scaled by the covered fraction into every sample, so the background's black is mixed into
// every edge, also the edge two triangles share.
namespace {

// The plane's depth at the centre of pixel (x, y), in double: triangles in one plane (a rectangle's
// two halves, two triangles at one depth) then get the same float depth.
float depth_at_centre(const Triangle& t, int x, int y) {
  const double px = x + 0.5, py = y + 0.5;
  auto cross = [&](const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
    return (double(b.x()) - a.x()) * (py - a.y()) - (double(b.y()) - a.y()) * (px - a.x());
  };
  const double area = cross(t.v[0], t.v[1]) + cross(t.v[1], t.v[2]) + cross(t.v[2], t.v[0]);
  const double alpha = cross(t.v[1], t.v[2]) / area, beta = cross(t.v[2], t.v[0]) / area;
  return float(alpha * t.v[0].z() + beta * t.v[1].z() + (1 - alpha - beta) * t.v[2].z());
}

}  // namespace

void rst::rasterizer::rasterize_triangle_msaa(const Triangle& t) {
  const float lo_x = std::min({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const float hi_x = std::max({t.v[0].x(), t.v[1].x(), t.v[2].x()});
  const float lo_y = std::min({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  const float hi_y = std::max({t.v[0].y(), t.v[1].y(), t.v[2].y()});
  const int x0 = std::max(0, int(std::floor(lo_x))), x1 = std::min(width - 1, int(std::floor(hi_x)));
  const int y0 = std::max(0, int(std::floor(lo_y))), y1 = std::min(height - 1, int(std::floor(hi_y)));
  const int n = pattern().count();
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      int covered = 0;
      for (int s = 0; s < n; ++s)
        if (insideTriangle(x + pattern().offsets[s].x(), y + pattern().offsets[s].y(), t.v)) ++covered;
      if (covered == 0) continue;
      const float depth = depth_at_centre(t, x, y);
      if (!(depth < sample_depth(x, y, 0))) continue;
      const Eigen::Vector3f colour = t.getColor() * (float(covered) / n);
      for (int s = 0; s < n; ++s) {
        sample_depth(x, y, s) = depth;
        set_sample(x, y, s, colour);
      }
    }
}
