#pragma once

// The reference side of a grading, prepared once and shared by every submission of a batch: the
// tests chosen, the task files each takes from the student, the reference build (reference_cache.h)
// and its outputs for every test input and mistake model.

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "evaluation/evaluation.h"
#include "evaluation/data/test_spec.h"
#include "common/manifest.h"
#include "course_layout.h"
#include "reference_cache.h"
#include "sandbox/sandbox.h"
#include "toolchain/compile.h"

namespace grader {

struct prepared_test {
  test_spec spec;
  bool build = false;                      // a "build" test: scored by evaluate_build(), no driver runs
  std::vector<std::string> student_files;  // the assignment's task files the test takes from the student
  std::filesystem::path expected;          // the reference's outputs
  std::vector<mistake_model> mistakes;
  std::vector<std::filesystem::path> mistake_outs;  // per mistake: the reference's outputs, or empty
};

struct grading_context {
  const manifest* kit = nullptr;
  const assignment_info* assignment = nullptr;
  const sandbox* box = nullptr;
  toolchain tools;
  reference_build reference;
  std::vector<prepared_test> tests;
  layout_choice layout = layout_choice::automatic;  // how submissions are read (grader grade --layout)
};

// The assignment's tests: grader/tests/<a>/ (when it exists) plus the extra folders, in that order,
// their points weighed by the conventions of grader/rubrics/<a>.json (when it exists).
std::vector<test_spec> load_assignment_tests(const manifest& kit, const std::string& assignment,
                                             const std::vector<std::filesystem::path>& extra_test_dirs);

// Which of the loaded tests to grade (all of them when empty).
using test_filter = std::function<bool(const test_spec&)>;

// Loads the tests (grader/tests/<a>/ plus extra folders; those `keep` accepts), builds the
// reference side and runs it on every test input and mistake model that is not cached yet. Throws
// spec_error for a bad test file or when no test is left, grader_fault when the reference side fails.
grading_context prepare_grading(const manifest& kit, const std::string& assignment,
                                const std::vector<std::filesystem::path>& extra_test_dirs, int jobs, const sandbox& box,
                                std::ostream* log, const test_filter& selected = {});

}  // namespace grader
