#pragma once

// The entries of build/bin/grader's smaller commands, which cli/main.cpp calls once it has parsed
// the command line; batch, selftest and bench have headers of their own. Each returns the exit
// status (docs/instructors/grader.md): 0 done, 1 a check failed, 2 a usage error (thrown as
// std::invalid_argument), 3 the grader failed (thrown as any other exception).

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "common/manifest.h"
#include "grading/course_layout.h"
#include "grading/test_selection.h"
#include "results/results_file.h"
#include "sandbox/sandbox.h"

namespace grader {

// grader list [<assignment>]: the assignments (or one), their tasks, tests and points.
int run_list(const manifest& kit, const std::string& assignment, const std::vector<std::filesystem::path>& extra_test_dirs,
             std::ostream& out);

struct rubric_options {
  std::string assignment;
  std::filesystem::path handout;  // empty: print the tables
  bool check = false;             // with a handout: change nothing, answer 1 when it is stale
  std::vector<std::filesystem::path> extra_test_dirs;
};

// grader rubric <assignment>: the handout's rubric and public-test tables.
int run_rubric(const manifest& kit, const rubric_options& options, std::ostream& out);

// The sandbox student code runs in. Refuses (throws) the bare rlimits mode, which hides no file,
// unless GRADER_ALLOW_UNSAFE_SANDBOX=1 or this is the student kit; says so in `log` when it falls
// back to it.
const sandbox& checked_sandbox(const manifest& kit, std::ostream& log);

struct grade_options {
  std::string assignment;
  std::filesystem::path submission, out;
  std::vector<std::filesystem::path> extra_test_dirs;
  test_selection selection;  // --task, --test
  int jobs = 1;
  results_format format = results_format::gradescope;
  layout_choice layout = layout_choice::automatic;  // --layout: the kit's task files or the course's own
};

// grader grade <assignment> <submission>: results.json, report.html and images/ in options.out,
// the result table on `out`.
int run_grade(const manifest& kit, const grade_options& options, const sandbox& box, std::ostream& out,
              std::ostream& log);

// grader reference <assignment>: builds and caches the reference's expected outputs.
int run_reference(const manifest& kit, const std::string& assignment,
                  const std::vector<std::filesystem::path>& extra_test_dirs, int jobs, const sandbox& box,
                  std::ostream& out, std::ostream& log);

// grader export-kit <dir>: the student kit, scanned; 3 when it holds what students must not see.
int run_export_kit(const manifest& kit, const std::filesystem::path& dir, int jobs, const sandbox& box,
                   std::ostream& out, std::ostream& log);

// grader package gradescope <assignment>: Gradescope's autograder zip.
int run_package_gradescope(const manifest& kit, const std::string& assignment, const std::filesystem::path& zip,
                           std::ostream& out);

}  // namespace grader
