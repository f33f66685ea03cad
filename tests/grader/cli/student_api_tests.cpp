// The wall around the student API (docs/students/README.md, "What your code may use"): a task file that
// includes an engine header (the exact core, the pipeline's shading or sampling helpers, the
// scene code, the app) does not compile, in the kit's build and in the grader, and the message
// names the header and says it is not part of the student API.
#include <catch2/catch.hpp>
#include <fstream>
#include <set>

#include "commands/bench.h"
#include "grading_helpers.h"
#include "sandbox/process.h"
#include "common/temp_dir.h"

using namespace grading_test;

namespace {

std::set<std::string> headers_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".h") names.insert(entry.path().filename().string());
  }
  return names;
}

}  // namespace

TEST_CASE("every engine header has a wall header that stops a student's compile and names it", "[student_api]") {
  REQUIRE(kit().student_api_dirs.size() == 2);
  const fs::path course = kit().student_api_dirs[0], wall = kit().student_api_dirs[1];
  const std::set<std::string> walled = headers_in(wall);
  std::set<std::string> engine;
  for (const fs::path& dir : kit().engine_include_dirs) {
    for (const std::string& name : headers_in(dir)) engine.insert(name);
  }
  REQUIRE(engine.size() > 20);
  CHECK(walled == engine);
  for (const std::string& name : headers_in(course)) CHECK(engine.count(name) == 0);  // no name in both

  grader::temp_dir dir("student-api-test-");
  for (const std::string& name : engine) {
    INFO(name);
    const fs::path source = dir.path() / "task.cpp";
    std::ofstream(source) << "#include \"rasterizer.h\"\n#include \"" << name << "\"\n";
    grader::process_spec compile;
    compile.argv = {kit().compiler.string(), "-E", "-I" + course.string(), "-I" + wall.string(), source.string(),
                    "-o", "/dev/null"};
    for (const fs::path& system : kit().system_include_dirs) compile.argv.push_back("-isystem" + system.string());
    compile.env = {"PATH=/usr/bin:/bin"};
    const grader::process_result compiled = grader::run_process(compile);
    CHECK((compiled.exited && compiled.exit_code != 0));
    CHECK(compiled.err.find(name + " is not part of the student API") != std::string::npos);
  }
}

TEST_CASE("a submission whose A2T2 calls the exact core does not compile in the grader, and is told why",
          "[student_api][slow]") {
  grader::temp_dir dir("student-api-grading-");
  const fs::path submission = dir.path() / "submission";
  grader::write_reference_submission(kit(), "a2", submission);
  std::ofstream(submission / "rasterize_triangle.cpp") << R"(#include "a2.h"
#include "barycentric.h"
#include "exact_raster.h"
#include "rasterizer.h"

void rst::rasterizer::rasterize_triangle(const Triangle& t) {
  for_each_covered_pixel(exact_triangle(t.v), width, height, [&](int x, int y) {
    set_pixel(Eigen::Vector3f(x, y, 0.5f), t.getColor());
  });
}
)";
  const graded g = grade("a2", submission, dir.path() / "out", {}, five_a2_tests);
  bool seen = false;
  for (const json& test : g.results["tests"]) {
    const std::string name = test.value("name", "");
    INFO(name);
    if (name.find("A2T2") == std::string::npos) {
      if (!is_build_test(test)) CHECK(test["score"] == test["max_score"]);  // only A2T2 (and the build) lose
      continue;
    }
    seen = true;
    CHECK(test["score"] == 0);
    const std::string output = test.value("output", "");
    CHECK(output.find("exact_raster.h is not part of the student API") != std::string::npos);
    CHECK(output.find("framework/exact/exact_raster.h") != std::string::npos);
  }
  CHECK(seen);
}
