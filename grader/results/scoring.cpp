#include "scoring.h"

#include <cmath>
#include <map>

#include "common/atomic_file.h"
#include "evaluation/evaluation.h"
#include "prairielearn_results.h"

namespace grader {

std::vector<std::string> test_numbers(const grading_result& result, const assignment_info& assignment) {
  std::map<size_t, int> seen;
  std::vector<std::string> numbers;
  for (const test_result& t : result.tests) {
    size_t task = 0;  // build tests and tests of other assignments' tasks come first, as "0.k"
    if (!t.spec.tasks.empty() && !(t.spec.input.is_object() && is_build_test(t.spec))) {
      for (size_t i = 0; i < assignment.tasks.size(); ++i) {
        if (assignment.tasks[i].id == t.spec.tasks.front()) task = i + 1;
      }
    }
    numbers.push_back(std::to_string(task) + "." + std::to_string(++seen[task]));
  }
  return numbers;
}

double max_points(const std::vector<test_spec>& tests) {
  double max = 0;
  for (const test_spec& t : tests) max += t.bonus ? 0 : t.points;
  return max;
}

double max_points(const grading_result& result) {
  double max = 0;
  for (const test_result& t : result.tests) max += t.spec.bonus ? 0 : t.spec.points;
  return max;
}

double total_score(const grading_result& result) {
  double score = 0;
  for (const test_result& t : result.tests) score += t.score;
  return std::round(score * 1e4) / 1e4;
}

std::string submission_summary(const grading_result& result) {
  std::string text;
  const double score = total_score(result), max = max_points(result);
  char total[96];
  std::snprintf(total, sizeof(total), "%g of %g points", score, max);
  text += std::string("Assignment ") + result.assignment + ": " + total + ".\n";
  if (!result.missing_files.empty()) {
    text += "Not in your submission (the untouched stub was graded instead):";
    for (const std::string& f : result.missing_files) text += " " + f;
    text += "\n";
  }
  if (!result.unknown_files.empty()) {
    text += "Ignored (not a task file of " + result.assignment + "):";
    for (const std::string& f : result.unknown_files) text += " " + f;
    text += "\n";
  }
  if (!result.build_log.empty()) text += "\n" + result.build_log;
  text += "\nYour code was compiled and run in a sandbox (" + result.sandbox + " mode" +
          (result.sandbox_limits.empty() ? "" : "; limits: " + result.sandbox_limits) + ").";
  return text;
}

nlohmann::json results_json(const grading_result& result, const assignment_info& assignment) {
  const std::vector<std::string> numbers = test_numbers(result, assignment);
  nlohmann::json tests = nlohmann::json::array();
  double total = 0;
  for (size_t i = 0; i < result.tests.size(); ++i) {
    const test_result& t = result.tests[i];
    nlohmann::json tags = t.spec.tasks;
    if (t.mistake) tags.push_back("mistake:" + *t.mistake);
    total += t.score;
    tests.push_back({{"name", t.spec.name},
                     {"number", numbers[i]},
                     {"score", t.score},
                     {"max_score", t.spec.points},
                     {"status", t.status == "passed" ? "passed" : "failed"},
                     {"output", t.output},
                     {"visibility", to_string(t.spec.visibility)},
                     {"tags", tags}});
  }
  return {{"score", std::round(total * 1e4) / 1e4}, {"execution_time", std::round(result.execution_time * 100) / 100},
          {"output", submission_summary(result)},   {"visibility", "visible"},
          {"stdout_visibility", "hidden"},          {"tests", tests}};
}

void write_results(const std::filesystem::path& out, const grading_result& result, const assignment_info& assignment,
                   results_format format) {
  const nlohmann::json results = format == results_format::prairielearn ? prairielearn_results_json(result, assignment)
                                                                        : results_json(result, assignment);
  // Text from student programs may hold invalid UTF-8: replaced, never a failure.
  write_file_atomic(out / "results.json",
                    results.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace grader
