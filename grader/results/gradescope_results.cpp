#include "gradescope_results.h"

#include <cmath>

#include "scoring.h"

namespace grader {

nlohmann::json results_json(const grading_result& result, const assignment_info& assignment) {
  const std::vector<std::string> numbers = test_numbers(result, assignment);
  nlohmann::json tests = nlohmann::json::array();
  for (size_t i = 0; i < result.tests.size(); ++i) {
    const test_result& t = result.tests[i];
    nlohmann::json tags = t.spec.tasks;
    if (t.mistake) tags.push_back("mistake:" + *t.mistake);
    tests.push_back({{"name", t.spec.name},
                     {"number", numbers[i]},
                     {"score", t.score},
                     {"max_score", t.spec.points},
                     {"status", to_string(t.status)},
                     {"output", t.output},
                     {"visibility", to_string(t.spec.visibility)},
                     {"tags", tags}});
  }
  return {{"score", total_score(result)}, {"execution_time", std::round(result.execution_time * 100) / 100},
          {"output", submission_summary(result)},   {"visibility", "visible"},
          {"stdout_visibility", "hidden"},          {"tests", tests}};
}

}  // namespace grader
