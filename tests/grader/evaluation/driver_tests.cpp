// The drivers' own code paths, with the reference tasks linked in: the vertex stage of a filled
// scene gives exactly what rst::rasterizer::draw draws (so a scene test grades what the app
// shows), transform_screen does what the mistake models need, a scene with a rotation axis
// uses get_rotation, and a scene the driver cannot draw is an input error naming the field.
#include <catch2/catch.hpp>
#include <fstream>

#include "a2.h"
#include "scene.h"
#include "scene_input.h"
#include "support/run_driver.h"

using nlohmann::json;

namespace {

// The course's two triangles as a test's scene input (scene_test_input.h), rotated by 25 degrees.
json course_scene(int samples) {
  json positions = json::array(), colors = json::array(), indices = json::array();
  for (const auto& p : a2_scene::positions) positions.push_back({p.x(), p.y(), p.z()});
  for (const auto& c : a2_scene::colors) colors.push_back({c.x(), c.y(), c.z()});
  for (const auto& i : a2_scene::indices) indices.push_back({i.x(), i.y(), i.z()});
  const json scene = {
      {"width", a2_scene::width},
      {"height", a2_scene::height},
      {"camera", {{"eye", {0, 0, 5}}, {"target", {0, 0, 0}}, {"fov_y_degrees", 45}, {"near", 0.1}, {"far", 50}}},
      {"objects", {{{"triangles", {{"positions", positions}, {"indices", indices}, {"colors", colors}}}}}},
      {"effects", {{"visibility", "depth_test"}, {"msaa", samples}}}};
  json input = {{"kind", "scene"}, {"scene", scene}, {"angle", 25}};
  if (samples > 1) input["sample_pattern"] = "grid";
  return input;
}

std::vector<float> read_floats(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<float> v(bytes.size() / sizeof(float));
  std::memcpy(v.data(), bytes.data(), v.size() * sizeof(float));
  return v;
}

}  // namespace

TEST_CASE("driver: a filled scene draws exactly what rasterizer::draw draws", "[grader][driver]") {
  for (int samples : {1, 4}) {
    INFO(samples << " samples");
    grader_test::temp_dir dir("driver_scene");
    const json output = driver::draw_scene(course_scene(samples), dir.path);
    CHECK_FALSE(output.contains("threw"));
    REQUIRE(output["screen_triangles"].size() == 2);

    rst::rasterizer r(a2_scene::width, a2_scene::height);
    if (samples > 1) r.set_sample_pattern(rst::sample_pattern::grid(2));
    r.set_model(get_model_matrix(25));
    r.set_view(get_view_matrix(a2_scene::eye_pos));
    r.set_projection(get_projection_matrix(45, 1, 0.1, 50));
    r.draw(r.load_positions(a2_scene::positions), r.load_indices(a2_scene::indices), r.load_colors(a2_scene::colors),
           rst::Primitive::Triangle);
    const std::vector<float> color = read_floats(dir.path / "color.f32");
    REQUIRE(color.size() == r.frame_buffer().size() * 3);
    size_t differ = 0;
    for (size_t i = 0; i < r.frame_buffer().size(); ++i)
      for (int c = 0; c < 3; ++c) differ += color[i * 3 + c] != r.frame_buffer()[i][c];
    CHECK(differ == 0);
    const std::vector<float> depth = read_floats(dir.path / "depth.f32");
    CHECK(depth == r.depth_buffer());
  }
}

TEST_CASE("driver: transform_screen reverses depth, drops clockwise triangles, shifts", "[grader][driver]") {
  std::vector<Triangle> tris(2);
  const Eigen::Vector3f ccw[3] = {{1, 1, 0.2f}, {5, 1, 0.2f}, {1, 5, 0.2f}};
  for (int k = 0; k < 3; ++k) {
    tris[0].setVertex(k, ccw[k]);
    tris[1].setVertex(k, ccw[(3 - k) % 3]);  // the same, clockwise
  }
  const auto reversed = driver::transform_screen(tris, {{"depth_reversed", true}});
  CHECK(reversed[0].v[0].z() == Approx(0.8f));
  const auto ccw_only = driver::transform_screen(tris, {{"drop_clockwise", true}});
  REQUIRE(ccw_only.size() == 1);
  CHECK(driver::signed_area(ccw_only[0]) > 0);
  const auto shifted = driver::transform_screen(tris, {{"offset", {0.5, 0.5}}});
  CHECK(shifted[1].v[2].x() == 5.5f);  // (5, 1) + (0.5, 0.5)
  CHECK(shifted[1].v[2].y() == 1.5f);
}

TEST_CASE("driver: a scene with rotation_axis (0, 0, 1) draws what get_model_matrix draws", "[grader][driver]") {
  grader_test::temp_dir dir("driver_axis");
  json by_model = course_scene(1), by_axis = course_scene(1);
  by_axis["rotation_axis"] = {0, 0, 1};
  for (const char* d : {"model", "axis", "x"}) std::filesystem::create_directories(dir.path / d);
  driver::draw_scene(by_model, dir.path / "model");
  driver::draw_scene(by_axis, dir.path / "axis");
  const auto a = read_floats(dir.path / "model" / "color.f32"), b = read_floats(dir.path / "axis" / "color.f32");
  size_t differ = 0;
  for (size_t i = 0; i < a.size(); ++i) differ += std::abs(a[i] - b[i]) > 0;
  CHECK(a.size() == b.size());
  CHECK(differ < 50);  // the two matrices differ in the last bits only
  by_axis["rotation_axis"] = {1, 0, 0};
  driver::draw_scene(by_axis, dir.path / "x");
  const auto c = read_floats(dir.path / "x" / "color.f32");
  differ = 0;
  for (size_t i = 0; i < a.size(); ++i) differ += std::abs(a[i] - c[i]) > 0;
  CHECK(differ > 1000);
}

TEST_CASE("driver: a scene that calls for an effect the driver does not draw is an input error", "[grader][driver]") {
  grader_test::temp_dir dir("driver_refused");
  json input = course_scene(1);
  input["scene"]["effects"]["shading"] = "phong";
  CHECK_THROWS_WITH(driver::draw_scene(input, dir.path),
                    Catch::Matchers::Contains("input.scene.effects.shading") && Catch::Matchers::Contains("phong"));
  input = course_scene(1);
  input["scene"]["objects"][0]["triangles"]["positions"][1] = {0, 1};
  CHECK_THROWS_WITH(driver::draw_scene(input, dir.path),
                    Catch::Matchers::Contains("input.scene: objects[0].triangles.positions[1]"));
}
