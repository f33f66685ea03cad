#include <catch2/catch.hpp>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "effects_test_scenes.h"
#include "scene_warnings.h"

using effects_test::bundled;
using effects_test::hand_scene;

namespace {

// The messages of the scene's check that contain `part`, of the given level.
size_t count(const rst::scene& s, rst::scene_message::level level, const std::string& part) {
  size_t n = 0;
  for (const rst::scene_message& m : rst::check_scene(s)) n += m.kind == level && m.text.find(part) != std::string::npos;
  return n;
}
constexpr auto warning = rst::scene_message::level::warning;
constexpr auto note = rst::scene_message::level::note;

}  // namespace

TEST_CASE("overlapping triangles without depth_test are a warning naming it, and shared edges are no overlap",
          "[effects]") {
  CHECK(count(hand_scene("{}"), warning, "does not call for depth_test") == 1);
  CHECK(count(hand_scene(R"({"visibility": "depth_test"})"), warning, "depth_test") == 0);
  // The square alone: two triangles sharing the diagonal cover each pixel once.
  rst::scene square = hand_scene("{}");
  square.objects.erase(square.objects.begin());
  CHECK(rst::check_scene(square).empty());
  // painter_cycle.json calls for the painter: the warning says where it fails.
  CHECK(count(bundled("painter_cycle.json", 300), warning, "depth_test is right") == 1);
  CHECK(rst::check_scene(bundled("a2_two_triangles.json")).empty());
}

TEST_CASE("a triangle behind the camera without clipping is a warning naming clipping", "[effects]") {
  const std::string text = R"({"camera": {"eye": [0, 0, 1]},
    "objects": [{"triangles": {"positions": [[-1, -1, 0], [1, -1, 0], [0, 0, 3]]}}], "effects": EFFECTS})";
  auto with = [&](const std::string& effects) {
    std::string t = text;
    t.replace(t.find("EFFECTS"), 7, effects);
    return rst::parse_scene(t, "behind.json");
  };
  CHECK(count(with("{}"), warning, "effects.clipping: 1 triangles of objects[0] reach behind the near plane") == 1);
  CHECK(count(with(R"({"clipping": true})"), warning, "clipping") == 0);
  CHECK(count(hand_scene(R"({"clipping": true})"), note, "nothing to clip") == 1);
}

TEST_CASE("a texture without texture coordinates or without a filter is a warning naming texture", "[effects]") {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "kit_effects_tests_warnings";
  std::filesystem::create_directories(folder);
  cv::imwrite((folder / "t.png").string(), cv::Mat(2, 2, CV_8UC3, cv::Scalar(0, 0, 255)));
  const std::string file = (folder / "s.json").string();
  const rst::scene no_uvs = rst::parse_scene(R"({"objects": [{"triangles": {"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]},
    "texture": "t.png"}], "effects": {"texture": "nearest"}})", file);
  const rst::scene no_filter = rst::parse_scene(R"({"objects": [{"mesh": {"shape": "plane"}, "texture": "t.png"}]})", file);
  std::filesystem::remove_all(folder);
  CHECK(count(no_uvs, warning, "effects.texture: objects[0] has a texture but no texture coordinates") == 1);
  CHECK(count(no_filter, warning, "effects.texture: objects[0] has a texture and the scene does not call for") == 1);
  CHECK(count(hand_scene(R"({"texture": "bilinear"})"), note, "no object has a texture") == 1);
}

TEST_CASE("effects the content cannot use are notes", "[effects]") {
  CHECK(count(hand_scene(R"({"lighting": "blinn_phong"})"), note, "with shading none it is not used") == 1);
  CHECK(count(hand_scene(R"({"shading": "phong"})"), note, "phong without lighting") == 1);
  CHECK(count(hand_scene(R"({"visibility": "depth_test", "shading": "gouraud", "lighting": "blinn_phong"})"), note,
              "no lights") == 1);
  CHECK(count(hand_scene(R"({"visibility": "depth_test", "shading": "gouraud", "lighting": "blinn_phong"})"), note,
              "has no normals") == 2);
  CHECK(count(hand_scene(R"({"wireframe": true, "msaa": 4})"), note, "effects.msaa: not used by a wireframe") == 1);
  CHECK(rst::check_scene(bundled("lit_sphere_phong.json")).empty());
}

TEST_CASE("ignored_effects names each effect called for and not drawn", "[effects]") {
  rst::effects wanted, drawn;
  wanted.shading = rst::shading::phong;
  wanted.msaa = 4;
  drawn.msaa = 4;
  drawn.visibility = rst::visibility::depth_test;
  const std::vector<std::string> ignored = rst::ignored_effects(wanted, drawn);
  REQUIRE(ignored.size() == 1);
  CHECK(ignored[0] == "effects.shading: phong is not drawn (drawn: none)");
  wanted.visibility = rst::visibility::painter;
  CHECK(rst::ignored_effects(wanted, drawn).size() == 2);
}
