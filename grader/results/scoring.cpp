#include "scoring.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace grader {

double round_points(double points) { return std::round(points * 1e4) / 1e4; }

test_result scored_test(const test_spec& spec, const evaluation& e) {
  test_result r;
  r.spec = spec;
  const double fraction = std::isfinite(e.fraction) ? std::clamp(e.fraction, 0.0, 1.0) : 0.0;
  r.score = round_points(fraction * spec.points);
  r.status = fraction >= 1 - 1e-9 ? test_status::passed : test_status::failed;
  r.output = e.message;
  if (r.status == test_status::failed && !spec.convention_note.empty())
    r.output += (r.output.empty() ? "" : "\n") + spec.convention_note;
  r.mistake = e.mistake;
  r.mistakes = e.mistakes;
  r.blank_mistakes = e.blank_mistakes;
  r.images = e.images;
  return r;
}

test_result failed_test(const test_spec& spec, const std::string& output) {
  test_result t;
  t.spec = spec;
  t.status = test_status::failed;
  t.output = output;
  return t;
}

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
  return round_points(score);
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

}  // namespace grader
