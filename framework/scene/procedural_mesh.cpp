#include "procedural_mesh.h"

#include <Eigen/Geometry>
#include <cmath>
#include <functional>

namespace rst {
namespace {

constexpr float two_pi = 6.28318530717958647692f;

// surface(u, v) gives a point and its unit normal; dP/du x dP/dv must point along the normal,
// so that the triangles are counter-clockwise seen from the side the normal points to.
using surface = std::function<void(float u, float v, Eigen::Vector3f& position, Eigen::Vector3f& normal)>;

// Appends a (columns+1) x (rows+1) patch of the surface. keep(column, row, second) says whether
// the quad's first (second = false) or second triangle is kept (the sphere drops its pole
// triangles, which have no area).
void append_patch(mesh& m, int columns, int rows, const surface& s,
                  const std::function<bool(int, int, bool)>& keep = nullptr) {
  const int base = static_cast<int>(m.positions.size());
  for (int row = 0; row <= rows; ++row) {
    for (int column = 0; column <= columns; ++column) {
      const float u = float(column) / float(columns), v = float(row) / float(rows);
      Eigen::Vector3f position, normal;
      s(u, v, position, normal);
      m.positions.push_back(position);
      m.normals.push_back(normal.normalized());
      m.uvs.emplace_back(u, v);
    }
  }
  const auto at = [&](int column, int row) { return base + row * (columns + 1) + column; };
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) {
      const int a = at(column, row), b = at(column + 1, row), c = at(column + 1, row + 1), d = at(column, row + 1);
      if (!keep || keep(column, row, false)) m.indices.emplace_back(a, b, c);
      if (!keep || keep(column, row, true)) m.indices.emplace_back(a, c, d);
    }
  }
}

}  // namespace

mesh make_plane(const plane_params& p) { return make_grid({p.width, p.depth, 1, 1}); }

mesh make_grid(const grid_params& p) {
  mesh m;
  append_patch(m, p.columns, p.rows, [&](float u, float v, Eigen::Vector3f& position, Eigen::Vector3f& normal) {
    position = {(u - 0.5f) * p.width, 0, (0.5f - v) * p.depth};
    normal = {0, 1, 0};
  });
  return m;
}

mesh make_cube(const cube_params& p) {
  // Each face: its normal n, and the directions t (u) and b (v) with t x b = n.
  struct face {
    Eigen::Vector3f n, t, b;
  };
  const face faces[] = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
  mesh m;
  for (const face& f : faces) {
    append_patch(m, 1, 1, [&](float u, float v, Eigen::Vector3f& position, Eigen::Vector3f& normal) {
      position = p.size * (0.5f * f.n + (u - 0.5f) * f.t + (v - 0.5f) * f.b);
      normal = f.n;
    });
  }
  return m;
}

mesh make_uv_sphere(const uv_sphere_params& p) {
  mesh m;
  const auto keep = [&](int, int row, bool second) {
    if (row == 0) return second;                // at the south pole a == b
    if (row == p.rings - 1) return !second;     // at the north pole c == d
    return true;
  };
  append_patch(
      m, p.segments, p.rings,
      [&](float u, float v, Eigen::Vector3f& position, Eigen::Vector3f& normal) {
        const float longitude = two_pi * u, latitude = 0.5f * two_pi * (v - 0.5f);
        normal = {std::cos(latitude) * std::cos(longitude), std::sin(latitude), -std::cos(latitude) * std::sin(longitude)};
        position = p.radius * normal;
      },
      keep);
  return m;
}

mesh make_torus(const torus_params& p) {
  mesh m;
  append_patch(m, p.segments, p.sides, [&](float u, float v, Eigen::Vector3f& position, Eigen::Vector3f& normal) {
    const float alpha = two_pi * u, beta = two_pi * v;
    normal = {std::cos(beta) * std::cos(alpha), std::sin(beta), -std::cos(beta) * std::sin(alpha)};
    const Eigen::Vector3f centre{p.major_radius * std::cos(alpha), 0, -p.major_radius * std::sin(alpha)};
    position = centre + p.minor_radius * normal;
  });
  return m;
}

}  // namespace rst
