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

TEST_CASE("driver: count_writes counts, per pixel, the triangles whose call changed it, and names the first two",
          "[grader][driver]") {
  // Four triangles on an 8 x 4 image, each call compared with the buffers before it: the square
  // [0.5, 3.5]^2 split along its diagonal (a shared edge through the centres of (1, 1) and (2, 2)),
  // a nearer triangle over part of it, and the first triangle again (same colour, same depth: the
  // z-buffer keeps what is there, so it changes nothing and claims nothing).
  const json lower = {{"v", {{0.5, 0.5, 0.5}, {3.5, 0.5, 0.5}, {3.5, 3.5, 0.5}}}, {"color", {200, 0, 0}}};
  const json upper = {{"v", {{0.5, 0.5, 0.5}, {3.5, 3.5, 0.5}, {0.5, 3.5, 0.5}}}, {"color", {0, 200, 0}}};
  const json nearer = {{"v", {{2, 0, 0.2}, {8, 0, 0.2}, {2, 4, 0.2}}}, {"color", {0, 0, 200}}};
  const json input = {{"kind", "screen_triangles"}, {"width", 8}, {"height", 4}, {"count_writes", true},
                      {"triangles", {lower, upper, nearer, lower}}};
  grader_test::temp_dir dir("driver_claims");
  const json output = driver::draw_screen_triangles(input, dir.path);
  CHECK_FALSE(output.contains("threw"));
  CHECK(output["writes"] == true);
  const std::vector<float> claims = read_floats(dir.path / "writes.f32");
  REQUIRE(claims.size() == 8 * 4 * 3);
  const auto at = [&](int x, int y) {  // +y up; the file is in get_index order (row 0 the top)
    const float* c = &claims[(size_t(3 - y) * 8 + x) * 3];
    return std::vector<int>{int(c[0]), int(c[1]), int(c[2])};
  };
  CHECK(at(7, 3) == std::vector<int>{0, -1, -1});  // outside every triangle
  CHECK(at(1, 2) == std::vector<int>{1, 1, -1});   // the upper triangle only
  CHECK(at(2, 1) == std::vector<int>{2, 0, 2});    // the lower one, then the nearer one over it
  CHECK(at(1, 1)[0] == 1);                         // on the shared edge: one of the two
}
