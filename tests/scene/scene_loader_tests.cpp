// The loader on the bundled scenes and on valid scenes written here: values, defaults, meshes.
#include <catch2/catch.hpp>
#include <filesystem>

#include "scene_loader.h"
#include "scene_test_files.h"

namespace {

const std::string scenes_dir = KIT_SCENES_DIR;

}  // namespace

TEST_CASE("every bundled scene loads", "[scene]") {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(scenes_dir)) {
    if (entry.path().extension() != ".json") continue;
    INFO(entry.path());
    const rst::scene s = rst::load_scene(entry.path().string());
    CHECK(!s.objects.empty());
    ++count;
  }
  CHECK(count >= 4);
}

TEST_CASE("a1_triangle.json holds the A1 app's triangle and camera", "[scene]") {
  const rst::scene s = rst::load_scene(scenes_dir + "/a1_triangle.json");
  CHECK(s.width == 700);
  CHECK(s.height == 700);
  CHECK(s.camera.eye == Eigen::Vector3f(0, 0, 5));
  CHECK(s.camera.fov_y_degrees == 45);
  CHECK(s.camera.near == 0.1f);
  CHECK(s.camera.far == 50);
  REQUIRE(s.objects.size() == 1);
  const rst::mesh& m = s.objects[0].mesh;
  REQUIRE(m.positions.size() == 3);
  CHECK(m.positions[0] == Eigen::Vector3f(2, 0, -2));
  CHECK(m.positions[1] == Eigen::Vector3f(0, 2, -2));
  CHECK(m.positions[2] == Eigen::Vector3f(-2, 0, -2));
  CHECK(m.indices == std::vector<Eigen::Vector3i>{{0, 1, 2}});
  CHECK(s.effects.wireframe);
  CHECK(s.effects.visibility == rst::visibility::none);
  CHECK(rst::model_matrix(s.objects[0].transform) == Eigen::Matrix4f::Identity());
}

TEST_CASE("a2 scenes hold the A2 app's two triangles and colours", "[scene]") {
  const rst::scene s = rst::load_scene(scenes_dir + "/a2_two_triangles.json");
  REQUIRE(s.objects.size() == 2);
  CHECK(s.objects[0].mesh.positions[2] == Eigen::Vector3f(-2, 0, -2));
  CHECK(s.objects[1].mesh.positions[0] == Eigen::Vector3f(3.5f, -1, -5));
  CHECK(s.objects[0].color == Eigen::Vector3f(217, 238, 185));
  CHECK(s.objects[1].color == Eigen::Vector3f(185, 217, 238));
  CHECK(s.effects.visibility == rst::visibility::depth_test);
  CHECK(s.effects.msaa == 1);
  CHECK(rst::load_scene(scenes_dir + "/a2_two_triangles_msaa.json").effects.msaa == 4);
  CHECK(rst::load_scene(scenes_dir + "/painter_cycle.json").effects.visibility == rst::visibility::painter);
}

TEST_CASE("a minimal scene takes every default of scene.h", "[scene]") {
  const rst::scene s = rst::parse_scene(R"({"objects": [{"mesh": {"shape": "cube"}}]})", "minimal.json");
  const rst::scene defaults;
  CHECK(s.width == defaults.width);
  CHECK(s.camera.eye == defaults.camera.eye);
  CHECK(s.camera.far == defaults.camera.far);
  CHECK(s.lights.empty());
  CHECK(s.effects.msaa == 1);
  CHECK(s.effects.shading == rst::shading::none);
  CHECK(!s.effects.clipping);
  REQUIRE(s.objects.size() == 1);
  CHECK(s.objects[0].name == "objects[0]");
  CHECK(s.objects[0].source == rst::mesh_source::procedural);
  CHECK(s.objects[0].mesh.indices.size() == 12);
  CHECK(!s.objects[0].material);
  CHECK(!s.objects[0].texture);
}

TEST_CASE("every field of the format is read", "[scene]") {
  scratch_folder folder("every_field");
  folder.write("wood.png", "not read at load time");
  const std::string file = folder.write("full.json", R"({
    "width": 320, "height": 240,
    "camera": {"eye": [1, 2, 3], "target": [0, 0, -1], "up": [0, 1, 0], "fov_y_degrees": 60, "near": 0.5, "far": 100},
    "objects": [
      {"name": "quad", "triangles": {"positions": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "indices": [[0,1,2],[0,2,3]],
        "colors": [[255,0,0],[0,255,0],[0,0,255],[1,2,3]], "normals": [[0,0,2],[0,0,1],[0,0,1],[0,0,1]],
        "uvs": [[0,0],[1,0],[1,1],[0,1]]},
       "transform": {"translate": [1, 2, 3], "rotate": {"axis": [0, 0, 1], "degrees": 90}, "scale": 2},
       "color": [10, 20, 30], "material": {"ka": [0.1, 0.1, 0.1], "kd": [0.2, 0.3, 0.4], "ks": [1, 1, 1], "shininess": 32},
       "texture": "wood.png"},
      {"mesh": {"shape": "torus", "major_radius": 2, "minor_radius": 0.5, "segments": 8, "sides": 4}}
    ],
    "lights": [{"position": [5, 5, 5], "intensity": [100, 100, 100]}],
    "effects": {"visibility": "depth_test", "msaa": 16, "clipping": true, "wireframe": false,
                "shading": "phong", "lighting": "blinn_phong", "texture": "bilinear"}
  })");
  const rst::scene s = rst::load_scene(file);
  CHECK(s.width == 320);
  CHECK(s.height == 240);
  CHECK(s.camera.target == Eigen::Vector3f(0, 0, -1));
  CHECK(s.camera.fov_y_degrees == 60);
  const rst::object& quad = s.objects.at(0);
  CHECK(quad.name == "quad");
  CHECK(quad.mesh.indices.size() == 2);
  CHECK(quad.mesh.colors[3] == Eigen::Vector3f(1, 2, 3));
  CHECK(quad.mesh.normals[0] == Eigen::Vector3f(0, 0, 1));  // normalised
  CHECK(quad.mesh.uvs[2] == Eigen::Vector2f(1, 1));
  CHECK(quad.transform.scale == Eigen::Vector3f(2, 2, 2));
  CHECK(quad.transform.rotate_degrees == 90);
  const Eigen::Vector4f moved = rst::model_matrix(quad.transform) * Eigen::Vector4f(1, 0, 0, 1);
  CHECK(moved.isApprox(Eigen::Vector4f(1, 4, 3, 1), 1e-6f));  // scaled, rotated to +y, translated
  CHECK(quad.color == Eigen::Vector3f(10, 20, 30));
  REQUIRE(quad.material);
  CHECK(quad.material->kd == Eigen::Vector3f(0.2f, 0.3f, 0.4f));
  CHECK(quad.material->shininess == 32);
  REQUIRE(quad.texture);
  CHECK(std::filesystem::equivalent(*quad.texture, folder.path / "wood.png"));
  CHECK(s.objects.at(1).mesh.positions.size() == 9 * 5);
  REQUIRE(s.lights.size() == 1);
  CHECK(s.lights[0].intensity == Eigen::Vector3f(100, 100, 100));
  CHECK(s.effects.msaa == 16);
  CHECK(s.effects.clipping);
  CHECK(s.effects.shading == rst::shading::phong);
  CHECK(s.effects.lighting == rst::lighting::blinn_phong);
  CHECK(s.effects.texture == rst::texture_filter::bilinear);
}

TEST_CASE("an OBJ path is relative to the scene file's folder", "[scene]") {
  scratch_folder folder("obj_relative");
  std::filesystem::create_directories(folder.path / "meshes");
  folder.write("meshes/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string file = folder.write("s.json", R"({"objects": [{"obj": "meshes/tri.obj"}]})");
  const rst::scene s = rst::load_scene(file);
  REQUIRE(s.objects.size() == 1);
  CHECK(s.objects[0].source == rst::mesh_source::obj);
  CHECK(s.objects[0].mesh.positions.size() == 3);
  CHECK(s.objects[0].mesh.positions[1] == Eigen::Vector3f(1, 0, 0));
}
