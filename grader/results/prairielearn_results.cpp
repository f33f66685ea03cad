#include "prairielearn_results.h"

#include <algorithm>
#include <cmath>

#include "common/atomic_file.h"
#include "common/points_text.h"
#include "report.h"
#include "scoring.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

std::string cut(const std::string& text) {
  if (text.size() <= kPrairieLearnTextBytes) return text;
  return text.substr(0, kPrairieLearnTextBytes) + "\n... (cut)";
}

// The points earned over the points possible, in [0, 1].
double score_fraction(const grading_result& result) {
  const double max = max_points(result), total = total_score(result);
  if (max <= 0) {
    bool all_passed = true;
    for (const test_result& t : result.tests) all_passed = all_passed && t.status == test_status::passed;
    return all_passed ? 1 : 0;
  }
  return std::clamp(std::round(total / max * 1e6) / 1e6, 0.0, 1.0);
}

std::string data_url(const fs::path& png) {
  try {
    return "data:image/png;base64," + base64(read_file(png));
  } catch (const std::exception&) {
    return "";
  }
}

// The test's image triples while they fit in `budget` (bytes of data: URLs left); how many did not.
nlohmann::json test_images(const test_result& t, std::size_t& budget, int& left_out) {
  nlohmann::json images = nlohmann::json::array();
  for (const image_triple& triple : t.images) {
    const std::pair<const char*, const fs::path*> parts[] = {
        {"Yours", &triple.yours}, {"Expected", &triple.expected}, {"Difference", &triple.difference}};
    nlohmann::json three = nlohmann::json::array();
    std::size_t bytes = 0;
    for (const auto& [label, path] : parts) {
      if (path->empty()) continue;
      std::string url = data_url(*path);
      if (url.empty()) continue;
      bytes += url.size();
      three.push_back({{"label", label}, {"url", std::move(url)}});
    }
    if (three.empty()) continue;
    if (bytes > budget) {
      ++left_out;
      continue;
    }
    budget -= bytes;
    for (nlohmann::json& image : three) images.push_back(std::move(image));
  }
  return images;
}

std::string test_message(const test_result& t) {
  if (t.spec.visibility != visibility::visible)
    return "A " + to_string(t.spec.visibility) + " test: only its score is shown.";
  if (t.status == test_status::passed) return "Passed.";
  if (t.mistake) return "Failed: classic mistake recognised: " + *t.mistake + ".";
  return "Failed.";
}

std::string test_description(const test_result& t, const std::string& number) {
  std::string text = "Test " + number + (t.spec.tasks.size() == 1 ? ", task" : ", tasks");
  for (size_t i = 0; i < t.spec.tasks.size(); ++i) text += (i ? ", " : " ") + t.spec.tasks[i];
  text += ".";
  if (t.spec.bonus) text += " A bonus test: its points come on top and can make up for points lost elsewhere.";
  return text;
}

}  // namespace

nlohmann::json prairielearn_results_json(const grading_result& result, const assignment_info& assignment) {
  if (!result.unreadable.empty()) {
    return {{"gradable", false},
            {"message", "The submission could not be read, so it was not graded (no attempt is used)."},
            {"format_errors", nlohmann::json::array({cut(result.unreadable)})},
            {"output", cut(result.build_log)},
            {"images", nlohmann::json::array()},
            {"tests", nlohmann::json::array()}};
  }
  const std::vector<std::string> numbers = test_numbers(result, assignment);
  std::size_t budget = kPrairieLearnImageBytes;
  int left_out = 0;
  nlohmann::json tests = nlohmann::json::array();
  for (size_t i = 0; i < result.tests.size(); ++i) {
    const test_result& t = result.tests[i];
    const bool shown = t.spec.visibility == visibility::visible;
    tests.push_back({{"name", t.spec.name},
                     {"description", test_description(t, numbers[i])},
                     {"points", t.score},
                     {"max_points", t.spec.points},
                     {"message", test_message(t)},
                     {"output", shown ? cut(t.output) : ""},
                     {"images", shown ? test_images(t, budget, left_out) : nlohmann::json::array()}});
  }
  std::string message = result.assignment + ": " + points_text(total_score(result)) + " of " +
                        points_text(max_points(result)) + " points.";
  if (left_out > 0) {
    message += " The images of " + std::to_string(left_out) +
               " comparisons are left out (PrairieLearn takes at most 1 MB of results).";
  }
  return {{"gradable", true},
          {"score", score_fraction(result)},
          {"message", message},
          {"output", cut(submission_summary(result))},
          {"images", nlohmann::json::array()},
          {"tests", tests}};
}

}  // namespace grader
