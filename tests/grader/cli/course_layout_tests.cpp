// Whole gradings of submissions in the GAMES101 skeleton's own layout (docs/instructors/course_layout.md),
// fixtures in course_layout/a1/ (written here from the course's API names; a mistake fixture
// holds only the file it changes and is graded overlaid on correct/): recognised and said so on
// the first line; scored test by test as the kit-layout sample of the same logic
// (grader/samples/a1/), with the same mistake names; a function left out scores 0 naming it; one
// through the engine earns nothing; a main.cpp that does not compile gets the compiler's errors
// and 0; --layout kit reads the folder as the kit's layout, as before.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "common/atomic_file.h"
#include "common/temp_dir.h"
#include "grading_helpers.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace grading_test;

namespace {

fs::path fixtures() { return kit().root / "tests" / "grader" / "cli" / "course_layout" / "a1"; }

// correct/ with the fixture's files over it, in `dir`.
fs::path course_submission(const fs::path& dir, const std::string& fixture) {
  const fs::path submission = dir / ("course-" + fixture);
  fs::create_directories(submission);
  fs::copy(fixtures() / "correct", submission, fs::copy_options::recursive);
  if (fixture != "correct") {
    fs::copy(fixtures() / fixture, submission, fs::copy_options::overwrite_existing | fs::copy_options::recursive);
  }
  return submission;
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

std::vector<std::string> mistake_tags(const json& test) {
  std::vector<std::string> tags;
  for (const json& tag : test["tags"])
    if (tag.get<std::string>().rfind("mistake:", 0) == 0) tags.push_back(tag);
  return tags;
}

bool is_a1t4(const json& test) { return test["name"].get<std::string>().rfind("A1T4", 0) == 0; }

// Every test scores as the kit layout's grading of the same logic, with the same mistake names;
// A1T4's (no points: the course's view matrix is not the kit's) are not graded, saying why.
void check_same_as_kit(const graded& course, const graded& kit_layout) {
  std::map<std::string, json> kit_tests;
  for (const json& t : kit_layout.results["tests"]) kit_tests[t["name"]] = t;
  REQUIRE(course.results["tests"].size() == kit_tests.size());
  for (const json& t : course.results["tests"]) {
    INFO(t["name"] << ":\n" << t["output"]);
    const json& k = kit_tests.at(t["name"]);
    CHECK(t["score"].get<double>() == Approx(k["score"].get<double>()));
    if (is_a1t4(t)) {
      CHECK(t["max_score"] == 0);
      CHECK(t["output"].get<std::string>().find("not graded in the course layout") != std::string::npos);
      continue;
    }
    CHECK(t["status"] == k["status"]);
    CHECK(mistake_tags(t) == mistake_tags(k));
  }
  CHECK(course.results["score"].get<double>() == Approx(kit_layout.results["score"].get<double>()));
}

}  // namespace

TEST_CASE("course layout: a correct A1 in the skeleton's files scores as grader/samples/a1/correct",
          "[grading][slow][course_layout][no_asan]") {
  grader::temp_dir dir("course-layout-test-");
  const graded course = grade("a1", course_submission(dir.path(), "correct"), dir.path() / "out-course");
  const graded kit_layout = grade("a1", kit().root / "grader" / "samples" / "a1" / "correct", dir.path() / "out-kit");
  CHECK(first_line(course.run.out).rfind("Course layout (the GAMES101 skeleton's files): main.cpp, rasterizer.cpp", 0) == 0);
  CHECK(first_line(kit_layout.run.out).rfind("Course layout", 0) == std::string::npos);
  check_same_as_kit(course, kit_layout);
  CHECK(course.results["score"].get<double>() == Approx(max_score(course.results)));
}

TEST_CASE("course layout: degrees as radians loses what grader/samples/a1/degrees_as_radians loses, naming it",
          "[grading][slow][course_layout][no_asan]") {
  grader::temp_dir dir("course-layout-test-");
  const graded course = grade("a1", course_submission(dir.path(), "degrees_as_radians"), dir.path() / "out-course");
  const graded kit_layout =
      grade("a1", kit().root / "grader" / "samples" / "a1" / "degrees_as_radians", dir.path() / "out-kit");
  check_same_as_kit(course, kit_layout);
  CHECK(course.results["score"].get<double>() < max_score(course.results));
  bool named = false;
  for (const json& t : course.results["tests"]) named = named || mistake_tags(t) == std::vector<std::string>{"mistake:degrees_as_radians"};
  CHECK(named);
}

TEST_CASE("course layout: a function left out of main.cpp scores 0 on its tests, naming the function expected",
          "[grading][slow][course_layout][no_asan]") {
  grader::temp_dir dir("course-layout-test-");
  const fs::path submission = course_submission(dir.path(), "correct");
  std::string main_cpp = grader::read_file(submission / "main.cpp");
  const size_t from = main_cpp.find("// Bonus:"), to = main_cpp.find("int main(");
  REQUIRE(from != std::string::npos);
  REQUIRE(to != std::string::npos);
  main_cpp.erase(from, to - from);  // no get_rotation: the bonus not done
  std::ofstream(submission / "main.cpp") << main_cpp;
  const graded g = grade("a1", submission, dir.path() / "out");
  for (const json& t : g.results["tests"]) {
    const std::string name = t["name"], output = t["output"];
    INFO(name << ":\n" << output);
    if (name.rfind("A1T3", 0) == 0) {
      CHECK(t["score"] == 0);
      CHECK(output.find("Your main.cpp defines no Eigen::Matrix4f get_rotation(Eigen::Vector3f axis, float angle)") !=
            std::string::npos);
    } else if (!is_a1t4(t)) {
      CHECK(t["status"] == "passed");
    }
  }
}

TEST_CASE("course layout: a function through the engine, declared by hand, earns nothing, as in the kit's layout",
          "[grading][slow][course_layout][no_asan]") {
  grader::temp_dir dir("course-layout-test-");
  const fs::path submission = course_submission(dir.path(), "correct");
  std::string main_cpp = grader::read_file(submission / "main.cpp");
  const std::string projection = "    projection = ortho_scale * ortho_translate * persp_to_ortho;\n";
  const size_t at = main_cpp.find(projection), function = main_cpp.find("Eigen::Matrix4f get_projection_matrix(");
  REQUIRE(at != std::string::npos);
  REQUIRE(function != std::string::npos);
  // The scene code's projection (framework/scene/), as student_api_tests.cpp declares it by hand.
  main_cpp.replace(at, projection.size(),
                   "    rst::camera c;\n    c.fov_y_degrees = eye_fov;\n    c.near = zNear;\n    c.far = zFar;\n"
                   "    projection = rst::projection_matrix(c, aspect_ratio);\n");
  main_cpp.insert(function, R"(namespace rst {
struct camera {
  Eigen::Vector3f eye{0, 0, 5};
  Eigen::Vector3f target{0, 0, 0};
  Eigen::Vector3f up{0, 1, 0};
  float fov_y_degrees = 45;
  float near = 0.1f;
  float far = 50;
};
Eigen::Matrix4f projection_matrix(const camera& c, float aspect_ratio);
}  // namespace rst

)");
  std::ofstream(submission / "main.cpp") << main_cpp;
  const graded g = grade("a1", submission, dir.path() / "out", {}, {"--test", "a1t2-course", "--test", "a1t1-20"});
  for (const json& t : g.results["tests"]) {
    const std::string name = t["name"], output = t["output"];
    INFO(name << ":\n" << output);
    if (name.rfind("A1T2", 0) == 0) {
      CHECK(t["score"] == 0);
      CHECK(output.find("Your get_projection_matrix (main.cpp) uses rst::projection_matrix(rst::camera const&, float)") !=
            std::string::npos);
      CHECK(output.find("the kit's engine") != std::string::npos);
    } else {
      CHECK(t["status"] == "passed");
    }
  }
}

TEST_CASE("course layout: a main.cpp that does not compile gets the compiler's errors and 0",
          "[grading][slow][course_layout][no_asan]") {
  grader::temp_dir dir("course-layout-test-");
  const graded g = grade("a1", course_submission(dir.path(), "does_not_compile"), dir.path() / "out");
  CHECK(g.results["score"] == 0);
  for (const json& t : g.results["tests"]) {
    const std::string output = t["output"];
    INFO(t["name"] << ":\n" << output);
    CHECK(t["status"] == "failed");
    if (is_a1t4(t)) continue;
    CHECK(output.find("main.cpp does not compile") != std::string::npos);
    CHECK(output.find("projecton") != std::string::npos);  // the compiler's own words
  }
}

TEST_CASE("course layout: --layout kit reads a course folder as the kit's layout, as before",
          "[grading][slow][course_layout][no_asan]") {
  grader::temp_dir dir("course-layout-test-");
  const graded g = grade("a1", course_submission(dir.path(), "correct"), dir.path() / "out", {}, {"--layout", "kit"});
  CHECK(g.run.out.find("Course layout") == std::string::npos);
  CHECK(g.results["output"].get<std::string>().find("Course layout") == std::string::npos);
  CHECK(g.results["score"] == 0);
  CHECK(g.run.out.find("missing (stub graded): model_matrix.cpp projection_matrix.cpp rotation.cpp view_matrix.cpp") !=
        std::string::npos);
  CHECK(g.run.out.find("ignored: CMakeLists.txt Triangle.cpp Triangle.hpp main.cpp rasterizer.cpp rasterizer.hpp") !=
        std::string::npos);
}

TEST_CASE("course layout: --layout takes course, kit or auto, and course only where it is read", "[grading][course_layout]") {
  grader::temp_dir dir("course-layout-test-");
  const grader::process_result wrong =
      run_grader({"grade", "a1", fixtures().string() + "/correct", "--out", (dir.path() / "out").string(), "--layout", "games"});
  CHECK(wrong.exit_code == 2);
  const grader::process_result a2 =
      run_grader({"grade", "a2", fixtures().string() + "/correct", "--out", (dir.path() / "out").string(), "--layout", "course"});
  CHECK(a2.exit_code == 2);
  CHECK(a2.err.find("a2 is not read in the course layout") != std::string::npos);
}
