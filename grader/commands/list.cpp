#include <algorithm>
#include <iomanip>

#include "commands.h"
#include "common/points_text.h"
#include "grading/grading_context.h"
#include "results/scoring.h"

namespace grader {

namespace {

void list_tasks(const assignment_info& a, const std::vector<test_spec>& tests, std::ostream& out) {
  for (const task_file& task : a.tasks) {
    double task_points = 0;
    int task_tests = 0;
    for (const test_spec& t : tests) {
      if (!is_build_test(t) && std::find(t.tasks.begin(), t.tasks.end(), task.id) != t.tasks.end()) {
        task_points += t.points;
        ++task_tests;
      }
    }
    out << "  " << task.id << "  " << std::left << std::setw(28) << task.file << std::right << std::setw(3) << task_tests
        << " tests " << std::setw(5) << points_text(task_points) << " points  " << task.title << "\n";
  }
}

void list_assignment(const manifest& kit, const std::string& name, const assignment_info& a,
                     const std::vector<std::filesystem::path>& extra_test_dirs, std::ostream& out) {
  const std::vector<test_spec> tests = load_assignment_tests(kit, name, extra_test_dirs);
  double bonus = 0;
  for (const test_spec& t : tests) bonus += t.bonus ? t.points : 0;
  out << name << ": " << tests.size() << " tests, " << points_text(max_points(tests)) << " points";
  if (bonus > 0) out << " + " << points_text(bonus) << " bonus";
  if (!a.upstream.empty()) {
    out << " (builds on";
    for (const std::string& up : a.upstream) out << " " << up;
    out << ")";
  }
  out << "\n";
  list_tasks(a, tests, out);
  for (const test_spec& t : tests) {
    out << "    " << std::left << std::setw(36) << t.id << std::right << std::setw(5) << points_text(t.points) << "  "
        << std::left << std::setw(15) << to_string(t.visibility) << t.name << "\n";
  }
}

}  // namespace

int run_list(const manifest& kit, const std::string& assignment,
             const std::vector<std::filesystem::path>& extra_test_dirs, std::ostream& out) {
  if (!extra_test_dirs.empty() && assignment.empty()) throw std::invalid_argument("list --tests: name the assignment");
  if (!assignment.empty()) kit.assignment(assignment);
  for (const auto& [name, a] : kit.assignments) {
    if (assignment.empty() || name == assignment) list_assignment(kit, name, a, extra_test_dirs, out);
  }
  return 0;
}

}  // namespace grader
