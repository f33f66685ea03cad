// OBJ loading from files the test writes: positions, triangulated polygons, normals, uvs.
#include <catch2/catch.hpp>

#include "obj_mesh.h"
#include "scene_test_files.h"

TEST_CASE("an OBJ quad with normals and uvs becomes two triangles", "[scene]") {
  scratch_folder folder("obj_quad");
  const std::string file = folder.write("quad.obj",
                                        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                        "vn 0 0 2\n"
                                        "f 1/1/1 2/2/1 3/3/1 4/4/1\n");
  const rst::mesh m = rst::load_obj(file);
  CHECK(m.indices.size() == 2);
  REQUIRE(m.positions.size() == 6);
  REQUIRE(m.normals.size() == 6);
  CHECK(m.normals[0] == Eigen::Vector3f(0, 0, 1));
  REQUIRE(m.uvs.size() == 6);
  for (size_t i = 0; i < 6; ++i) CHECK(m.uvs[i] == m.positions[i].head<2>());  // each corner's own uv
  CHECK(m.colors.empty());
}

TEST_CASE("an OBJ without normals or uvs has none", "[scene]") {
  scratch_folder folder("obj_plain");
  const rst::mesh m = rst::load_obj(folder.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  CHECK(m.positions.size() == 3);
  CHECK(m.normals.empty());
  CHECK(m.uvs.empty());
}

TEST_CASE("a missing OBJ file is an error naming it", "[scene]") {
  CHECK_THROWS_WITH(rst::load_obj("/nonexistent/mesh.obj"), Catch::Contains("/nonexistent/mesh.obj"));
}
