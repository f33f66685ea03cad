#pragma once

// Test helpers for the full-pipeline hard cases: view-space triangles drawn through
// rst::rasterizer with the reference A1 projection and the reference A2 rasterize_triangle, and
// oracles computed independently in double precision: near-plane clipping in view space, the
// pinhole projection, and pixel-by-pixel comparison with the expected convex polygon.

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "a1.h"
#include "rasterizer.h"
#include "support/geometry.h"
#include "support/screen_space.h"

namespace kit_robustness {

struct camera {
  double fov = 45, aspect = 1, z_near = 0.1, z_far = 50;
  int width = 64, height = 64;
};

// Draws view-space triangles (the camera at the origin looking down -z) with the reference
// projection for cam, identity model and view.
inline void draw_view_space(rst::rasterizer& r, const camera& cam, const std::vector<Eigen::Vector3f>& positions,
                            const std::vector<Eigen::Vector3i>& indices, const std::vector<Eigen::Vector3f>& colors) {
  r.set_model(Eigen::Matrix4f::Identity());
  r.set_view(Eigen::Matrix4f::Identity());
  r.set_projection(get_projection_matrix(float(cam.fov), float(cam.aspect), float(cam.z_near), float(cam.z_far)));
  const auto pos = r.load_positions(positions);
  const auto ind = r.load_indices(indices);
  const auto col = r.load_colors(colors);
  r.draw(pos, ind, col, rst::Primitive::Triangle);
}

// Sutherland-Hodgman against the near plane z_view = -z_near in view space, in double: the part
// of the convex polygon with z <= -z_near, in order.
inline std::vector<Eigen::Vector3d> clip_near_view(const std::vector<Eigen::Vector3d>& polygon, double z_near) {
  std::vector<Eigen::Vector3d> out;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector3d& a = polygon[i];
    const Eigen::Vector3d& b = polygon[(i + 1) % polygon.size()];
    const double da = -z_near - a.z(), db = -z_near - b.z();  // >= 0: in front of the near plane
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(a + da / (da - db) * (b - a));
  }
  if (out.size() < 3) out.clear();
  return out;
}

inline std::vector<Eigen::Vector2d> project_polygon(const std::vector<Eigen::Vector3d>& view, const camera& cam) {
  std::vector<Eigen::Vector2d> screen;
  for (const auto& p : view)
    screen.push_back(kit_test::project_to_screen(p, cam.fov, cam.aspect, cam.width, cam.height));
  return screen;
}

// Pixels whose centre is farther than `margin` pixels from the polygon's boundary must be lit
// exactly when inside it; closer ones may go either way.
struct coverage_check {
  int checked = 0, wrong = 0;
  std::string expected_ascii;
};

inline coverage_check compare_coverage(const rst::rasterizer& r, const std::vector<Eigen::Vector2d>& polygon,
                                       double margin) {
  coverage_check c;
  for (int y = 0; y < r.buffer_height(); ++y)
    for (int x = 0; x < r.buffer_width(); ++x) {
      const double m = polygon.empty() ? -1.0 : kit_test::signed_margin(polygon, {x + 0.5, y + 0.5});
      if (std::abs(m) <= margin) continue;
      ++c.checked;
      if (!kit_test::pixel(r, x, y).isZero() != (m > 0)) ++c.wrong;
    }
  c.expected_ascii = kit_test::ascii(r.buffer_width(), r.buffer_height(), [&](int x, int y) {
    return !polygon.empty() && kit_test::signed_margin(polygon, {x + 0.5, y + 0.5}) > 0 ? '#' : '.';
  });
  return c;
}

// The depth the kit gives a view-space point at distance d in front of the eye
// (docs/students/conventions.md): NDC z = (n + f) / (n - f) - 2 n f / ((n - f) z) with n = -zNear,
// f = -zFar, z = -d, and depth = (1 - NDC z) / 2, which simplifies to
// zFar (d - zNear) / (d (zFar - zNear)).
inline double exact_depth(double d, double z_near, double z_far) {
  return z_far * (d - z_near) / (d * (z_far - z_near));
}

}  // namespace kit_robustness
