#include "selftest.h"

#include <algorithm>
#include <cmath>

#include "grading/grade.h"
#include "common/points_text.h"
#include "results/result_table.h"
#include "grading/submission_output.h"
#include "common/temp_dir.h"
#include "grading/test_selection.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

std::string indented(const std::string& text) {
  std::string result = "    ";
  for (char c : text) {
    result += c;
    if (c == '\n') result += "    ";
  }
  while (!result.empty() && (result.back() == ' ' || result.back() == '\n')) result.pop_back();
  return result + "\n";
}

}  // namespace

int run_selftest(const manifest& kit, const selftest_options& options, const sandbox& box, std::ostream& out,
                 std::ostream& log) {
  const assignment_info& assignment = kit.assignment(options.assignment);
  const fs::path submission =
      options.submission.empty() ? kit.root / "assignments" / options.assignment : options.submission;
  if (!fs::exists(submission)) throw std::invalid_argument("no such submission: " + submission.string());
  const fs::path out_dir = options.out.empty() ? kit.build_dir / "selftest" / options.assignment : options.out;
  const auto is_public = [](const test_spec& t) { return t.visibility == visibility::visible; };
  const test_filter selected =
      selection_filter(options.selection, kit, options.assignment, options.extra_test_dirs, is_public, "public test");
  const grading_context context =
      prepare_grading(kit, options.assignment, options.extra_test_dirs, options.jobs, box, &log, selected);

  out << options.assignment << " self-test: " << context.tests.size() << " public test"
      << (context.tests.size() == 1 ? "" : "s") << " on " << submission.string() << "\n";
  const std::unique_ptr<temp_dir> work = make_work_dir();
  const grading_result r = grade_into(context, submission, submission.string(), out_dir, work->path(), options.jobs);
  grading_result shown = r;
  shown.unknown_files.clear();  // the student's folder holds the app, the handout, ...: not worth a line
  print_result_table(out, shown, assignment, out_dir);

  size_t passed = 0;
  for (const test_result& t : r.tests) passed += t.status == test_status::passed;
  const bool all_passed = passed == r.tests.size();
  for (const test_result& t : r.tests) {
    if (t.status == test_status::passed) continue;
    out << "\nFAILED " << t.spec.id << ": " << t.spec.name << "\n" << indented(t.output);
  }
  out << "\n" << passed << " of " << r.tests.size() << " public tests passed.";
  if (all_passed) {
    out << " The hidden tests check further cases of the same rubric rows (the handout's rubric lists them).\n";
  } else {
    out << " The feedback above, and the pictures in the report, say what went wrong.\n";
  }
  return all_passed ? 0 : 1;
}

}  // namespace grader
