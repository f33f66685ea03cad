#include "prairielearn_schema.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "json_fields.h"

namespace {

using nlohmann::json;

void check_keys(const json& object, const std::set<std::string>& allowed, const std::set<std::string>& required,
                const std::string& where, std::vector<std::string>& errors) {
  check_fields(object, allowed, required, "PrairieLearn's results", where, errors);
}

void check_string(const json& object, const std::string& key, const std::string& where,
                  std::vector<std::string>& errors) {
  if (object.contains(key) && !object[key].is_string())
    errors.push_back(where + ": \"" + key + "\" is not a string (" + object[key].type_name() + ")");
}

bool is_number(const json& object, const std::string& key) {
  return object.contains(key) && object[key].is_number() && std::isfinite(object[key].get<double>());
}

bool is_base64(const std::string& text) {
  if (text.empty() || text.size() % 4 != 0) return false;
  const size_t pad = text.find('=');
  if (pad != std::string::npos && (pad + 2 < text.size() || text.find_first_not_of('=', pad) != std::string::npos))
    return false;
  return std::all_of(text.begin(), text.begin() + long(std::min(pad, text.size())),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/'; });
}

void check_images(const json& object, const std::string& where, std::vector<std::string>& errors) {
  if (!object.contains("images")) return;
  if (!object["images"].is_array()) {
    errors.push_back(where + ": \"images\" is not an array");
    return;
  }
  size_t i = 0;
  for (const json& image : object["images"]) {
    const std::string at = where + ".images[" + std::to_string(i++) + "]";
    if (!image.is_object()) {
      errors.push_back(at + " is not an object with label and url");
      continue;
    }
    check_keys(image, {"label", "url"}, {"label", "url"}, at, errors);
    check_string(image, "label", at, errors);
    const std::string prefix = "data:image/png;base64,";
    if (!image.contains("url") || !image["url"].is_string()) {
      errors.push_back(at + ": \"url\" is not a string");
    } else if (image["url"].get<std::string>().rfind(prefix, 0) != 0 ||
               !is_base64(image["url"].get<std::string>().substr(prefix.size()))) {
      errors.push_back(at + ": \"url\" is not a base64 PNG data URL");
    }
  }
}

}  // namespace

std::vector<std::string> prairielearn_schema_errors(const json& results, double possible, bool strict) {
  std::vector<std::string> errors;
  if (!results.is_object()) return {"results.json is not a JSON object"};
  if (results.dump(-1, ' ', false, json::error_handler_t::replace).size() > 1000 * 1000) errors.push_back("results.json is over PrairieLearn's 1 MB");
  const bool gradable = !results.contains("gradable") || results["gradable"] == true;
  check_keys(results, {"gradable", "score", "message", "output", "images", "tests", "format_errors"},
             strict ? std::set<std::string>{"gradable", "message", "output", "images", "tests"} : std::set<std::string>{},
             "top level", errors);
  if (results.contains("gradable") && !results["gradable"].is_boolean())
    errors.push_back("top level: \"gradable\" is not a boolean");
  if (gradable && !results.contains("score")) errors.push_back("top level: gradable, and no \"score\"");
  if (results.contains("score") && (!is_number(results, "score") || results["score"].get<double>() < 0 ||
                                    results["score"].get<double>() > 1)) {
    errors.push_back("top level: \"score\" is not a number in [0, 1]");
  }
  for (const char* key : {"message", "output"}) check_string(results, key, "top level", errors);
  if (results.contains("format_errors")) {
    const json& f = results["format_errors"];
    const bool ok = f.is_string() || (f.is_array() && std::all_of(f.begin(), f.end(), [](const json& e) {
                                        return e.is_string();
                                      }));
    if (!ok) errors.push_back("top level: \"format_errors\" is neither a string nor an array of strings");
    if (gradable) errors.push_back("top level: \"format_errors\" in a gradable result");
  }
  check_images(results, "top level", errors);
  if (!results.contains("tests")) return errors;
  if (!results["tests"].is_array()) {
    errors.push_back("top level: \"tests\" is not an array");
    return errors;
  }
  double points = 0, max_points = 0;
  size_t i = 0;
  for (const json& t : results["tests"]) {
    const std::string where = "tests[" + std::to_string(i++) + "]";
    if (!t.is_object()) {
      errors.push_back(where + " is not an object");
      continue;
    }
    check_keys(t, {"name", "description", "points", "max_points", "message", "output", "images"},
               strict ? std::set<std::string>{"name", "description", "points", "max_points", "message", "output",
                                              "images"}
                      : std::set<std::string>{"name"},
               where, errors);
    for (const char* key : {"name", "description", "message", "output"}) check_string(t, key, where, errors);
    for (const char* key : {"points", "max_points"}) {
      if (t.contains(key) && !is_number(t, key)) errors.push_back(where + ": \"" + key + "\" is not a finite number");
    }
    if (is_number(t, "points") && is_number(t, "max_points")) {
      const double p = t["points"].get<double>(), max = t["max_points"].get<double>();
      if (p < 0) errors.push_back(where + ": \"points\" is negative");
      if (p > max + 1e-9) errors.push_back(where + ": \"points\" is above \"max_points\"");
      points += p;
      max_points += max;
    }
    check_images(t, where, errors);
  }
  if (gradable && is_number(results, "score") && !results["tests"].empty()) {
    const double of = possible >= 0 ? possible : max_points;
    const double expected = of > 0 ? std::min(1.0, points / of) : results["score"].get<double>();
    if (std::abs(results["score"].get<double>() - expected) > 1e-6)
      errors.push_back("top level: \"score\" is not the tests' points over the points possible");
  }
  return errors;
}
