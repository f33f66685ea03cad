#include "commands.h"
#include "common/atomic_file.h"
#include "grading/grading_context.h"
#include "kit/rubric.h"

namespace grader {

int run_rubric(const manifest& kit, const rubric_options& options, std::ostream& out) {
  const std::string& assignment = options.assignment;
  kit.assignment(assignment);
  const rubric r = load_rubric(kit.root / "grader" / "rubrics" / (assignment + ".json"));
  const std::string section =
      rubric_begin_marker(assignment) + "\n\n" +
      rubric_markdown(r, load_assignment_tests(kit, assignment, options.extra_test_dirs), assignment) + "\n";
  if (options.check && options.handout.empty()) throw std::invalid_argument("rubric --check needs --handout FILE");
  if (options.handout.empty()) {
    out << section;
    return 0;
  }
  const std::string handout = options.handout.string();
  const std::string old_text = read_file(handout);
  const std::string new_text = handout_with_rubric(old_text, section, handout);
  if (new_text == old_text) {
    out << handout << ": the rubric is up to date\n";
    return 0;
  }
  if (options.check) {
    out << handout << ": the rubric is stale; run: build/bin/grader rubric " << assignment << " --handout " << handout
        << "\n";
    return 1;
  }
  write_file_atomic(handout, new_text);
  out << handout << ": rubric updated\n";
  return 0;
}

}  // namespace grader
