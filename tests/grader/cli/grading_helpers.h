#pragma once

// What the whole-grading tests share (grading_tests.cpp, integrity_*_tests.cpp): build/bin/grader
// run as an instructor runs it, a hostile submission made from the reference's task files, and
// the check that its harm stays in A2T1's tests.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "common/manifest.h"
#include "sandbox/process.h"

namespace grading_test {

namespace fs = std::filesystem;
using nlohmann::json;

const grader::manifest& kit();

struct graded {
  grader::process_result run;
  json results;
  fs::path out;
};

// The test's environment without GRADER_SANDBOX, plus `extra` ("NAME=value").
std::vector<std::string> environment(const std::vector<std::string>& extra);
// build/bin/grader --manifest <the build's> <args>, with a 600 s limit; `pass_fd` (when set) is
// handed to the grader as its fd 3, as a shell may leave one open.
grader::process_result run_grader(const std::vector<std::string>& args, const std::vector<std::string>& env = {},
                                  int pass_fd = -1);
// grader grade <assignment> <submission> --out <out> --jobs 2 <selection>: exit 0 and a results.json
// in Gradescope's format are required.
graded grade(const std::string& assignment, const fs::path& submission, const fs::path& out,
             const std::vector<std::string>& env = {}, const std::vector<std::string>& selection = {},
             int pass_fd = -1);

bool has_tag(const json& test, const std::string& tag);
bool is_build_test(const json& test);
double max_score(const json& results);

// A submission of the reference's task files (write_reference_submission), with inside_triangle.cpp (A2T1) given a
// hostile prologue and a static initializer that runs before the driver's main().
fs::path hostile_submission(const fs::path& dir, const std::string& prologue, const std::string& initializer);

enum class expect { a2t1_fails_at_run_time, a2t1_does_not_compile, full_marks };

// Five of A2's tests (grader grade --test): two of A2T1's, one of each other task's and the format
// test. A hostile submission is graded on them, so that what A2T1's file does is seen to stay in
// A2T1's tests without waiting for every A2T1 test to run out of time, and so are the batches.
extern const std::vector<std::string> five_a2_tests;

// Grades the hostile submission and checks: exit 0, the schema, A2T1's tests failed with
// `phrase` in their feedback (or all passed), every other test passed, the score the grader's.
void check_hostile(const std::string& prologue, const std::string& initializer, expect outcome,
                   const std::string& phrase, const std::vector<std::string>& env = {}, int pass_fd = -1);

// A2T2's rasterize_triangle.cpp with its own float inside test, a course-level bounding-box loop;
// `edge_rule` decides an edge function e of the counter-clockwise order (return false: the centre
// is outside), e.g. "if (e < 0) return false;" includes every edge.
std::string own_inside_test_rasterizer(const std::string& edge_rule);

// The fallback mode (with Landlock when the kernel has it), and the bare rlimits mode (allowed as
// unsafe: the grader refuses it otherwise).
extern const std::vector<std::string> rlimits;
extern const std::vector<std::string> bare_rlimits;
bool bubblewrap_works();
bool landlock_works();

}  // namespace grading_test
