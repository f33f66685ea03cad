#include "gradescope_schema.h"

#include <cmath>
#include <set>

#include "json_fields.h"

namespace {

using nlohmann::json;

const std::set<std::string> visibilities = {"hidden", "after_due_date", "after_published", "visible"};

void check_keys(const json& object, const std::set<std::string>& allowed, const std::set<std::string>& required,
                const std::string& where, std::vector<std::string>& errors) {
  check_fields(object, allowed, required, "Gradescope's format", where, errors);
}

void check_type(const json& object, const std::string& key, json::value_t type, const std::string& where,
                std::vector<std::string>& errors) {
  if (!object.contains(key)) return;
  const json& v = object.at(key);
  const bool ok = type == json::value_t::number_float ? v.is_number() : v.type() == type;
  if (!ok) errors.push_back(where + ": \"" + key + "\" has the wrong type (" + v.type_name() + ")");
}

bool is_visibility(const json& v) { return v.is_string() && visibilities.count(v.get<std::string>()); }

void check_top_level(const json& results, bool strict, std::vector<std::string>& errors) {
  check_keys(
      results,
      {"score", "execution_time", "output", "output_format", "test_output_format", "test_name_format", "visibility",
       "stdout_visibility", "extra_data", "tests", "leaderboard"},
      strict ? std::set<std::string>{"score", "execution_time", "output", "visibility", "stdout_visibility", "tests"}
             : std::set<std::string>{},
      "top level", errors);
  check_type(results, "score", json::value_t::number_float, "top level", errors);
  check_type(results, "execution_time", json::value_t::number_float, "top level", errors);
  check_type(results, "output", json::value_t::string, "top level", errors);
  check_type(results, "tests", json::value_t::array, "top level", errors);
  for (const char* key : {"visibility", "stdout_visibility"}) {
    if (results.contains(key) && !is_visibility(results[key])) {
      errors.push_back(std::string("top level: \"") + key +
                       "\" is not one of hidden, after_due_date, after_published, visible");
    }
  }
  if (results.contains("execution_time") && results["execution_time"].is_number() &&
      results["execution_time"].get<double>() < 0) {
    errors.push_back("top level: \"execution_time\" is negative");
  }
}

// A test's fields, apart from its score.
void check_test_fields(const json& t, const std::string& where, bool strict, std::vector<std::string>& errors) {
  check_keys(
      t,
      {"score", "max_score", "status", "name", "name_format", "number", "output", "output_format", "tags", "visibility",
       "extra_data"},
      strict ? std::set<std::string>{"name", "number", "score", "max_score", "status", "output", "visibility", "tags"}
             : std::set<std::string>{},
      where, errors);
  for (const char* key : {"score", "max_score"}) check_type(t, key, json::value_t::number_float, where, errors);
  for (const char* key : {"name", "number", "output", "status"})
    check_type(t, key, json::value_t::string, where, errors);
  check_type(t, "tags", json::value_t::array, where, errors);
  if (t.contains("tags") && t["tags"].is_array()) {
    for (const json& tag : t["tags"]) {
      if (!tag.is_string()) errors.push_back(where + ": a tag is not a string");
    }
  }
  if (t.contains("status") && t["status"].is_string() && t["status"] != "passed" && t["status"] != "failed") {
    errors.push_back(where + ": \"status\" is neither passed nor failed");
  }
  if (t.contains("visibility") && !is_visibility(t["visibility"])) {
    errors.push_back(where + ": \"visibility\" is not one of hidden, after_due_date, after_published, visible");
  }
}

// A test's score, against its max_score and status (the test has a numeric score).
void check_test_score(const json& t, const std::string& where, std::vector<std::string>& errors) {
  const double score = t["score"].get<double>();
  if (score < 0 || !std::isfinite(score)) errors.push_back(where + ": \"score\" is negative or not finite");
  if (t.contains("max_score") && t["max_score"].is_number() && score > t["max_score"].get<double>() + 1e-9) {
    errors.push_back(where + ": \"score\" is above \"max_score\"");
  }
  if (t.contains("status") && t["status"] == "passed" && t.contains("max_score") &&
      std::abs(score - t["max_score"].get<double>()) > 1e-9) {
    errors.push_back(where + ": \"passed\" with less than the full score");
  }
}

// The total: a top-level score, or one in every test; both given, the one is the sum of the others.
void check_total(const json& results, double sum, bool every_test_scored, std::vector<std::string>& errors) {
  if (!results.contains("score") && !every_test_scored) {
    errors.push_back("top level: no \"score\", and not every test has one (Gradescope needs one or the other)");
  }
  if (results.contains("score") && results["score"].is_number() && every_test_scored &&
      std::abs(results["score"].get<double>() - sum) > 1e-6) {
    errors.push_back("top level: \"score\" is not the sum of the tests' scores");
  }
}

}  // namespace

std::vector<std::string> gradescope_schema_errors(const json& results, bool strict) {
  std::vector<std::string> errors;
  if (!results.is_object()) return {"results.json is not a JSON object"};
  check_top_level(results, strict, errors);
  double sum = 0;
  bool every_test_scored = true;
  if (results.contains("tests") && results["tests"].is_array()) {
    size_t i = 0;
    for (const json& t : results["tests"]) {
      const std::string where = "tests[" + std::to_string(i++) + "]";
      if (!t.is_object()) {
        errors.push_back(where + " is not an object");
        continue;
      }
      check_test_fields(t, where, strict, errors);
      if (t.contains("score") && t["score"].is_number()) {
        sum += t["score"].get<double>();
        check_test_score(t, where, errors);
      } else {
        every_test_scored = false;
      }
    }
  }
  check_total(results, sum, every_test_scored, errors);
  return errors;
}
