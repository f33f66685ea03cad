#include "commands.h"
#include "common/temp_dir.h"
#include "grading/submission_output.h"
#include "results/result_table.h"

namespace grader {

int run_grade(const manifest& kit, const grade_options& options, const sandbox& box, std::ostream& out,
              std::ostream& log) {
  const std::string& a = options.assignment;
  if (!std::filesystem::exists(options.submission))
    throw std::invalid_argument("no such submission: " + options.submission.string());
  if (options.layout == layout_choice::course && !course_layout_supported(kit, a)) {
    throw std::invalid_argument("--layout course: " + a + " is not read in the course layout" +
                                (kit.has_reference ? " (so far a1 only)" : " by the student kit"));
  }
  grading_context context = prepare_grading(kit, a, options.extra_test_dirs, options.jobs, box, &log,
                                            selection_filter(options.selection, kit, a, options.extra_test_dirs));
  context.layout = options.layout;
  const std::unique_ptr<temp_dir> work = make_work_dir();
  const grading_result r = grade_into(context, options.submission, options.submission.string(), options.out,
                                      work->path(), options.jobs, options.format);
  print_result_table(out, r, *context.assignment, options.out);
  return 0;
}

int run_reference(const manifest& kit, const std::string& assignment,
                  const std::vector<std::filesystem::path>& extra_test_dirs, int jobs, const sandbox& box,
                  std::ostream& out, std::ostream& log) {
  const grading_context context = prepare_grading(kit, assignment, extra_test_dirs, jobs, box, &log);
  size_t models = 0;
  for (const prepared_test& t : context.tests) models += t.mistakes.size();
  out << assignment << ": reference outputs of " << context.tests.size() << " tests and " << models
      << " mistake models are in " << context.reference.dir.string() << "\n";
  return 0;
}

}  // namespace grader
