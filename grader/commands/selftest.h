#pragma once

// The student's self-test: the public tests (the test files marked "visible") run on the student's
// own task files exactly as the grader runs them — the same intake, sandboxed compile, driver,
// comparison, feedback and report — so what a student sees before submitting is what the grader
// will say about those tests. Unlike `grade`, the exit status tells whether every selected test
// passed, so it can gate a script or a CTest.

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "common/manifest.h"
#include "sandbox/sandbox.h"
#include "grading/test_selection.h"

namespace grader {

struct selftest_options {
  std::string assignment;
  std::filesystem::path submission;            // empty: <kit>/assignments/<assignment>, the student's files
  std::filesystem::path out;                   // empty: <build>/selftest/<assignment>
  test_selection selection;                    // --task, --test
  std::vector<std::filesystem::path> extra_test_dirs;
  int jobs = 2;
};

// 0: every selected public test passed; 1: some failed (their feedback is printed).
int run_selftest(const manifest& kit, const selftest_options& options, const sandbox& box, std::ostream& out,
                 std::ostream& log);

}  // namespace grader
