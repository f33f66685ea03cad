// Procedural meshes: vertex and triangle counts, unit normals, uvs in [0, 1], and on the closed
// meshes every triangle counter-clockwise seen from outside, its vertex normals outwards.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <functional>

#include "procedural_mesh.h"

namespace {

void check_attributes(const rst::mesh& m) {
  REQUIRE(m.normals.size() == m.positions.size());
  REQUIRE(m.uvs.size() == m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    INFO("vertex " << i);
    CHECK(m.normals[i].norm() == Approx(1).margin(1e-5));
    CHECK(m.uvs[i].minCoeff() >= 0);
    CHECK(m.uvs[i].maxCoeff() <= 1);
  }
  for (const Eigen::Vector3i& t : m.indices) {
    CHECK(t.minCoeff() >= 0);
    CHECK(t.maxCoeff() < static_cast<int>(m.positions.size()));
  }
}

// outward(p): the outward direction of the closed surface at p.
void check_outward(const rst::mesh& m, const std::function<Eigen::Vector3f(const Eigen::Vector3f&)>& outward) {
  for (size_t i = 0; i < m.indices.size(); ++i) {
    const Eigen::Vector3i& t = m.indices[i];
    const Eigen::Vector3f a = m.positions[t[0]], b = m.positions[t[1]], c = m.positions[t[2]];
    const Eigen::Vector3f face = (b - a).cross(c - a);
    INFO("triangle " << i);
    REQUIRE(face.norm() > 0);
    CHECK(face.dot(outward((a + b + c) / 3)) > 0);
    for (int k = 0; k < 3; ++k) CHECK(m.normals[t[k]].dot(face) > 0);
  }
}

}  // namespace

TEST_CASE("plane and grid: counts, +y normals, uvs", "[scene]") {
  const rst::mesh plane = rst::make_plane({2, 3});
  CHECK(plane.positions.size() == 4);
  CHECK(plane.indices.size() == 2);
  check_attributes(plane);
  const rst::mesh grid = rst::make_grid({2, 3, 4, 5});
  CHECK(grid.positions.size() == 5 * 6);
  CHECK(grid.indices.size() == 2 * 4 * 5);
  check_attributes(grid);
  check_outward(grid, [](const Eigen::Vector3f&) { return Eigen::Vector3f(0, 1, 0); });
  const Eigen::AlignedBox3f box = [&] {
    Eigen::AlignedBox3f b;
    for (const auto& p : grid.positions) b.extend(p);
    return b;
  }();
  CHECK(box.min().isApprox(Eigen::Vector3f(-1, 0, -1.5f)));
  CHECK(box.max().isApprox(Eigen::Vector3f(1, 0, 1.5f)));
}

TEST_CASE("cube: 24 vertices, 12 outward triangles of a cube of the given size", "[scene]") {
  const rst::mesh cube = rst::make_cube({2});
  CHECK(cube.positions.size() == 24);
  CHECK(cube.indices.size() == 12);
  check_attributes(cube);
  for (const auto& p : cube.positions) CHECK(p.cwiseAbs().maxCoeff() == Approx(1));
  check_outward(cube, [](const Eigen::Vector3f& p) { return p; });
}

TEST_CASE("uv sphere: counts, radius, outward winding and normals", "[scene]") {
  const rst::mesh sphere = rst::make_uv_sphere({1.5f, 12, 7});
  CHECK(sphere.positions.size() == 13 * 8);
  CHECK(sphere.indices.size() == 2 * 12 * (7 - 1));
  check_attributes(sphere);
  for (const auto& p : sphere.positions) CHECK(p.norm() == Approx(1.5));
  check_outward(sphere, [](const Eigen::Vector3f& p) { return p; });
}

TEST_CASE("torus: counts, outward winding and normals", "[scene]") {
  const rst::torus_params params{2, 0.5f, 10, 6};
  const rst::mesh torus = rst::make_torus(params);
  CHECK(torus.positions.size() == 11 * 7);
  CHECK(torus.indices.size() == 2 * 10 * 6);
  check_attributes(torus);
  // Outwards: away from the nearest point of the tube's centre circle.
  check_outward(torus, [&](const Eigen::Vector3f& p) {
    const Eigen::Vector3f around(p.x(), 0, p.z());
    return Eigen::Vector3f(p - params.major_radius * around.normalized());
  });
  for (const auto& p : torus.positions) {
    const Eigen::Vector3f around(p.x(), 0, p.z());
    CHECK((p - params.major_radius * around.normalized()).norm() == Approx(0.5));
  }
}
