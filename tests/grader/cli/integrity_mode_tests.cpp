// The sandbox's modes (issue 15, item 7): the bare rlimits mode, which hides no file, runs only
// when asked for as unsafe; no expected picture of a hidden test is written where the grading's
// output folder holds the student's feedback.

#include <catch2/catch.hpp>

#include "grading_helpers.h"
#include "common/temp_dir.h"

using namespace grading_test;

TEST_CASE("integrity: the grader refuses the bare rlimits mode unless it is allowed as unsafe", "[grading][integrity]") {
  grader::temp_dir dir("mode-test-");
  const fs::path out = dir.path() / "out";
  const std::vector<std::string> args = {"grade",  "a2",        kit().stub("a2", "inside_triangle.cpp").string(),
                                         "--out",  out.string(), "--test",
                                         "a2-format"};
  const grader::process_result refused = run_grader(args, {"GRADER_SANDBOX=rlimits-no-landlock"});
  INFO(refused.out << refused.err);
  CHECK(refused.exit_code == 3);
  CHECK(refused.err.find("refusing to run student code in the bare rlimits sandbox") != std::string::npos);
  CHECK(refused.err.find("GRADER_ALLOW_UNSAFE_SANDBOX=1") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "results.json"));

  const grader::process_result allowed = run_grader(args, bare_rlimits);
  INFO(allowed.out << allowed.err);
  CHECK(allowed.exit_code == 0);
  CHECK(fs::exists(out / "results.json"));
}

TEST_CASE("integrity: no picture of a hidden test is written, a public test's are", "[grading][slow][integrity][no_asan]") {
  // no_asan: which pictures are written does not depend on the build.
  // The stubs draw nothing: both tests fail with images too large for ASCII (a2t2-thin is hidden,
  // 64 x 48; a2t2-course-scene public).
  grader::temp_dir dir("mode-test-");
  const fs::path stubs = dir.path() / "stubs";
  fs::create_directories(stubs);
  for (const grader::task_file& task : kit().assignment("a2").tasks) fs::copy_file(kit().stub("a2", task.file), stubs / task.file);
  const graded g = grade("a2", stubs, dir.path() / "out", {}, {"--test", "a2t2-thin", "--test", "a2t2-course-scene"});
  size_t hidden = 0, shown = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir.path() / "out")) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".png") continue;
    INFO(name);
    hidden += name.find("a2t2-thin") != std::string::npos;
    shown += name.find("a2t2-course-scene") != std::string::npos;
  }
  CHECK(hidden == 0);
  CHECK(shown > 0);
  for (const json& t : g.results["tests"]) CHECK(t["status"] == "failed");
}
