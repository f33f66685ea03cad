// The test-file loader (grader/test_spec.cpp): errors that name the file, the field and what was
// expected; and the shipped test files: they load, and their points follow the handouts' rubrics.
#include <algorithm>
#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <set>

#include "support/assignments.h"
#include "support/run_driver.h"
#include "evaluation/data/rubric_file.h"
#include "evaluation/data/test_spec.h"

using Catch::Matchers::Contains;
using grader::load_test;
using grader::load_tests;
using grader::spec_error;
using nlohmann::json;

namespace {

json valid_call() {
  return json::parse(R"({
    "id": "a1t1-x", "name": "A1T1 the model matrix", "tasks": ["A1T1"], "points": 1, "visibility": "hidden",
    "input": {"kind": "call", "function": "get_model_matrix", "args": [20]},
    "metric": {"kind": "matrix", "abs_tolerance": 1e-5, "full_credit_at": 0, "zero_credit_at": 1}})");
}

json valid_screen() {
  return json::parse(R"({
    "id": "a2t2-x", "name": "A2T2 one triangle", "tasks": ["A2T2"], "points": 2, "visibility": "visible",
    "input": {"kind": "screen_triangles", "width": 8, "height": 8, "samples": 1,
              "triangles": [{"v": [[1, 1, 0.5], [7, 2, 0.5], [3, 7, 0.5]], "color": [255, 0, 0]}]},
    "metric": {"kind": "coverage", "ambiguous_distance": 1e-3, "zero_credit_at": 10}})");
}

// A test of the course's two triangles as an inline scene (scene_test_input.h).
json valid_scene() {
  return json::parse(R"({
    "id": "a2t2-s", "name": "A2T2 a scene", "tasks": ["A2T2"], "points": 1,
    "input": {"kind": "scene", "angle": 10, "scene": {
      "width": 32, "height": 24,
      "objects": [{"triangles": {"positions": [[2, 0, -2], [0, 2, -2], [-2, 0, -2]]}, "color": [200, 100, 50]},
                  {"mesh": {"shape": "plane"}, "transform": {"translate": [0, -1, -3]}}],
      "effects": {"visibility": "depth_test"}}},
    "metric": {"kind": "coverage", "zero_credit_at": 10}})");
}

// Writes j into a file of the temporary folder and loads it for `assignment`; returns the error.
std::string error_of(const json& j, const std::string& assignment, const std::string& text = "") {
  grader_test::temp_dir dir("loader");
  const auto file = dir.path / "broken.json";
  std::ofstream(file) << (text.empty() ? j.dump(2) : text);
  try {
    load_test(file, assignment);
  } catch (const spec_error& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Contains(file.string()));
    return what;
  }
  FAIL("the test file was accepted:\n" << (text.empty() ? j.dump(2) : text));
  return "";
}

}  // namespace

TEST_CASE("loader: a valid test file loads with its fields and the defaults", "[grader][loader]") {
  grader_test::temp_dir dir("loader_ok");
  std::ofstream(dir.path / "t.json") << valid_call().dump();
  const grader::test_spec t = load_test(dir.path / "t.json", "a1");
  CHECK(t.id == "a1t1-x");
  CHECK(t.assignment == "a1");
  CHECK(t.tasks == std::vector<std::string>{"A1T1"});
  CHECK(t.points == 1);
  CHECK(t.visibility == grader::visibility::hidden);
  CHECK(t.time_limit_s == 10);
  CHECK(t.metric.kind == "matrix");
  CHECK(t.metric.params["abs_tolerance"] == 1e-5);
  CHECK_FALSE(t.metric.params.contains("kind"));
  CHECK(t.rubric == "A1T1");
  CHECK_FALSE(t.bonus);
  CHECK(grader::to_string(grader::visibility::after_due_date) == "after_due_date");
}

TEST_CASE("loader: each broken field is named, with what was expected", "[grader][loader]") {
  json j = valid_call();
  j.erase("id");
  CHECK_THAT(error_of(j, "a1"), Contains("\"id\": missing") && Contains("unique id"));

  j = valid_call();
  j["visibility"] = "public";
  CHECK_THAT(error_of(j, "a1"),
             Contains("\"visibility\"") && Contains("visible, hidden, after_due_date or after_published"));

  j = valid_call();
  j["tasks"] = {"A2T1"};
  CHECK_THAT(error_of(j, "a1"), Contains("\"tasks[0]\"") && Contains("not a task of a1") && Contains("A1T1, A1T2"));

  j = valid_call();
  j["points"] = -1;
  CHECK_THAT(error_of(j, "a1"), Contains("\"points\"") && Contains("out of range"));

  j = valid_call();
  j["metric"]["kind"] = "psnr";
  CHECK_THAT(error_of(j, "a1"), Contains("\"metric.kind\"") && Contains("\"psnr\" is unknown") && Contains("coverage"));

  j = valid_call();
  j["metric"]["tolerance"] = 1;
  CHECK_THAT(error_of(j, "a1"),
             Contains("\"metric.tolerance\"") && Contains("unknown field") && Contains("abs_tolerance"));

  j = valid_call();
  j["metric"]["zero_credit_at"] = 0;
  CHECK_THAT(error_of(j, "a1"), Contains("\"metric.zero_credit_at\"") && Contains("larger than full_credit_at"));

  j = valid_call();
  j["visiblity"] = "hidden";
  CHECK_THAT(error_of(j, "a1"), Contains("\"visiblity\"") && Contains("unknown field"));

  j = valid_call();
  j["id"] = "A1 T1";
  CHECK_THAT(error_of(j, "a1"), Contains("\"id\"") && Contains("lower-case"));

  j = valid_call();
  j["name"] = "the model matrix";
  CHECK_THAT(error_of(j, "a1"), Contains("\"name\"") && Contains("does not start with one of its tasks"));

  j = valid_call();
  j["time_limit_s"] = 0;
  CHECK_THAT(error_of(j, "a1"), Contains("\"time_limit_s\""));

  CHECK_THAT(error_of(json(), "a1", "{\"id\": \"x\", "), Contains("is not valid JSON"));
  CHECK_THAT(error_of(json(), "a1", "[1, 2]"), Contains("expected a JSON object"));
}

TEST_CASE("loader: inputs are checked against the assignment's functions and kinds", "[grader][loader]") {
  json j = valid_call();
  j["input"]["kind"] = "render";
  CHECK_THAT(error_of(j, "a1"),
             Contains("\"input.kind\"") && Contains("call, screen_triangles, shaded_triangles, scene or build"));

  j = valid_call();
  j["input"]["function"] = "insideTriangle";
  CHECK_THAT(error_of(j, "a1"),
             Contains("\"input.function\"") && Contains("not a function of a1") && Contains("get_model_matrix"));

  j = valid_call();
  j["input"]["function"] = "get_projection_matrix";
  CHECK_THAT(error_of(j, "a1"), Contains("\"tasks\"") && Contains("A1T2, which is not in \"tasks\""));

  j = valid_call();
  j["input"]["args"] = {20, 30};
  CHECK_THAT(error_of(j, "a1"), Contains("\"input.args\"") && Contains("get_model_matrix(rotation_angle)"));

  j = valid_call();
  j["input"]["args"] = {"twenty"};
  CHECK_THAT(error_of(j, "a1"), Contains("\"input.args[0]\"") && Contains("not a number"));

  j = valid_call();
  j["input"]["calls"] = {{20}};
  CHECK_THAT(error_of(j, "a1"), Contains("either \"args\""));

  j = valid_call();
  j["input"]["expected"] = json::array();
  CHECK_THAT(error_of(j, "a1"), Contains("\"input.expected\"") && Contains("never holds expected outputs"));

  j = valid_call();
  j["metric"] = {{"kind", "boolean"}};
  CHECK_THAT(error_of(j, "a1"), Contains("\"metric.kind\"") && Contains("does not return true or false"));

  j = valid_call();
  j["metric"] = {{"kind", "coverage"}};
  CHECK_THAT(error_of(j, "a1"), Contains("compares images"));

  j = valid_screen();
  j["input"]["triangles"][0]["v"] = {{1, 1, 0.5}, {7, 2, 0.5}};
  CHECK_THAT(error_of(j, "a2"), Contains("\"input.triangles[0].v\"") && Contains("3 vertices"));

  j = valid_screen();
  j["input"]["triangles"][0]["color"] = {300, 0, 0};
  CHECK_THAT(error_of(j, "a2"), Contains("\"input.triangles[0].color[0]\"") && Contains("[0, 255]"));

  j = valid_screen();
  j["input"]["samples"] = 2;
  CHECK_THAT(error_of(j, "a2"), Contains("\"input.samples\"") && Contains("1 or 4"));

  j = valid_screen();
  j["input"]["samples"] = 4;
  CHECK_THAT(error_of(j, "a2"), Contains("\"tasks\"") && Contains("A2T3"));

  j = valid_screen();
  j["input"]["width"] = 0;
  CHECK_THAT(error_of(j, "a2"), Contains("\"input.width\""));

  j = valid_screen();
  j["tasks"] = {"A1T1"};
  CHECK_THAT(error_of(j, "a2"), Contains("\"tasks[0]\"") && Contains("not a task of a2"));

  j = valid_screen();
  j["metric"] = {{"kind", "build"}};
  CHECK_THAT(error_of(j, "a2"), Contains("\"metric.kind\"") && Contains("build"));

  j = valid_screen();
  j.erase("metric");
  CHECK_THAT(error_of(j, "a2"), Contains("\"metric\": missing"));

  j = valid_screen();
  j["tasks"] = {"A1T1"};
  j["name"] = "A1T1 filled";
  CHECK_THAT(error_of(j, "a1"), Contains("rasterization task"));
}

TEST_CASE("loader: a folder of tests, sorted, with unique ids", "[grader][loader]") {
  grader_test::temp_dir dir("loader_dir");
  std::filesystem::create_directories(dir.path / "one");
  std::filesystem::create_directories(dir.path / "two");
  json a = valid_call(), b = valid_call();
  b["id"] = "a1t1-y";
  std::ofstream(dir.path / "one" / "b.json") << a.dump();
  std::ofstream(dir.path / "one" / "a.json") << b.dump();
  std::ofstream(dir.path / "one" / "notes.txt") << "not a test";
  const auto tests = load_tests({dir.path / "one"}, "a1");
  REQUIRE(tests.size() == 2);
  CHECK(tests[0].id == "a1t1-y");

  std::ofstream(dir.path / "two" / "c.json") << a.dump();
  try {
    load_tests({dir.path / "one", dir.path / "two"}, "a1");
    FAIL("a duplicate id was accepted");
  } catch (const spec_error& e) {
    CHECK_THAT(std::string(e.what()), Contains("c.json") && Contains("b.json") && Contains("\"a1t1-x\""));
  }
  CHECK_THROWS_WITH(load_tests({dir.path / "three"}, "a1"), Contains("three") && Contains("not a folder"));
}

TEST_CASE("the shipped tests load, and their points follow the handouts' rubrics", "[grader][loader]") {
  // Points per rubric row: grader/rubrics/<a>.json (the handouts' tables are generated from it),
  // after its conventions have weighed the tests.
  for (const std::string& assignment : grader_test::assignments()) {
    INFO("grader/tests/" << assignment);
    const std::filesystem::path tests_dir = std::filesystem::path(GRADER_TESTS_DIR) / assignment;
    const grader::rubric r = grader::load_rubric(tests_dir / ".." / ".." / "rubrics" / (assignment + ".json"));
    auto tests = load_tests({tests_dir}, assignment);
    grader::weigh_conventions(tests, r);
    std::map<std::string, double> points;
    std::map<std::string, int> count;
    int visible = 0, hidden = 0;
    for (const auto& t : tests) {
      INFO(t.file);
      points[t.rubric] += t.points;
      ++count[t.rubric];
      (t.visibility == grader::visibility::visible ? visible : hidden)++;
      const auto row = std::find_if(r.rows.begin(), r.rows.end(), [&](const grader::rubric_row& x) { return x.id == t.rubric; });
      REQUIRE(row != r.rows.end());
      CHECK(t.bonus == row->bonus);
    }
    for (const grader::rubric_row& row : r.rows) {
      INFO("rubric row " << row.id);
      CHECK(points[row.id] == Approx(row.points));
      // Several tests per row; a row of no points may have none (A3's models bonus: the instructor grades it).
      if (row.id != "format" && row.points > 0) CHECK(count[row.id] >= 2);
    }
    CHECK(visible >= 1);
    CHECK(hidden >= (assignment == "a0" ? 0 : 5));
  }
}

TEST_CASE("loader: a scene input is a scene in the scene format, read by the scene loader", "[grader][loader]") {
  grader_test::temp_dir dir("loader_scene");
  std::ofstream(dir.path / "t.json") << valid_scene().dump();
  const grader::test_spec t = load_test(dir.path / "t.json", "a2");
  REQUIRE(t.scene);
  CHECK(t.scene->filled);
  CHECK(t.scene->samples == 1);
  CHECK(t.scene->triangles == 3);  // the triangle and the plane's two

  // By file: the repository's scene file, whose content replaces "scene_file" for the driver.
  json j = valid_scene();
  j["input"].erase("scene");
  j["input"]["scene_file"] = "scenes/a2_two_triangles_msaa.json";
  j["input"]["sample_pattern"] = "grid";
  j["tasks"] = {"A2T3"};
  j["name"] = "A2T3 a scene file";
  std::ofstream(dir.path / "f.json") << j.dump();
  const grader::test_spec f = load_test(dir.path / "f.json", "a2");
  CHECK_FALSE(f.input.contains("scene_file"));
  CHECK(f.input["scene"]["effects"]["msaa"] == 4);
  CHECK(f.scene->samples == 4);
  CHECK(grader::samples_per_pixel(f) == 4);
}

TEST_CASE("loader: a broken scene names the test file and the scene's field", "[grader][loader]") {
  json j = valid_scene();
  j["input"]["scene"]["objects"][0]["triangles"]["positions"][1] = {0, 2};
  CHECK_THAT(error_of(j, "a2"),
             Contains("input.scene: objects[0].triangles.positions[1]") && Contains("an array of 3 numbers"));

  j = valid_scene();
  j["input"]["scene"]["camera"] = {{"near", 2}, {"far", 1}};
  CHECK_THAT(error_of(j, "a2"), Contains("input.scene: camera") && Contains("far > near"));

  j = valid_scene();
  j["input"]["positions"] = {{0, 0, 0}};  // the old input's fields are not a scene's
  CHECK_THAT(error_of(j, "a2"), Contains("\"input.positions\"") && Contains("unknown field"));

  j = valid_scene();
  j["input"]["scene_file"] = "scenes/a2_two_triangles.json";
  CHECK_THAT(error_of(j, "a2"), Contains("\"input.scene\"") && Contains("not both or neither"));

  j = valid_scene();
  j["input"].erase("scene");
  j["input"]["scene_file"] = "scenes/no_such_scene.json";
  CHECK_THAT(error_of(j, "a2"), Contains("\"input.scene_file\"") && Contains("no_such_scene.json: cannot open"));

  j = valid_scene();
  j["input"].erase("angle");
  CHECK_THAT(error_of(j, "a2"), Contains("\"input.angle\": missing"));
}

TEST_CASE("loader: a scene that calls for what the driver does not draw is refused", "[grader][loader]") {
  json j = valid_scene();
  j["input"]["scene"]["effects"]["shading"] = "gouraud";
  CHECK_THAT(error_of(j, "a2"), Contains("\"input.scene.effects.shading\"") && Contains("gouraud is not drawn"));

  j = valid_scene();
  j["input"]["scene"]["effects"]["visibility"] = "painter";
  CHECK_THAT(error_of(j, "a2"), Contains("\"input.scene.effects.visibility\"") && Contains("painter is not drawn"));

  j = valid_scene();
  j["input"]["scene"]["lights"] = json::array({json::object()});
  CHECK_THAT(error_of(j, "a2"), Contains("\"input.scene.lights\"") && Contains("no lighting"));

  j = valid_scene();
  j["input"]["scene"]["objects"][1]["material"] = json::object();
  CHECK_THAT(error_of(j, "a2"), Contains("\"input.scene.objects[1].material\""));

  j = valid_scene();  // the standard 4-sample positions: A2T3 is graded on the 2 x 2 grid
  j["input"]["scene"]["effects"]["msaa"] = 4;
  j["tasks"] = {"A2T3"};
  j["name"] = "A2T3 a scene";
  CHECK_THAT(error_of(j, "a2"), Contains("\"input.scene.effects.msaa\"") && Contains("\"sample_pattern\": \"grid\""));

  j = valid_scene();
  j["input"]["sample_pattern"] = "grid";
  CHECK_THAT(error_of(j, "a2"), Contains("\"input.sample_pattern\"") && Contains("effects.msaa 4"));

  j = valid_scene();  // a wireframe has one sample per pixel
  j["input"]["scene"]["effects"] = {{"wireframe", true}, {"msaa", 2}};
  CHECK_THAT(error_of(j, "a2"), Contains("\"input.scene.effects.msaa\"") && Contains("2 is not drawn"));

  j = valid_scene();  // a scene file of the repository that calls for shading
  j["input"].erase("scene");
  j["input"]["scene_file"] = "scenes/lit_sphere_phong.json";
  CHECK_THAT(error_of(j, "a2"),
             Contains("\"input.scene_file\": scenes/lit_sphere_phong.json: effects.") && Contains("is not drawn"));
}
