#pragma once

// What the results.json schema checks (gradescope_schema.h, prairielearn_schema.h) share: an
// object's fields against the format's allowed and required ones.

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

// One error per field not in `allowed` ("... is not a field of <format>") and per missing `required` one.
inline void check_fields(const nlohmann::json& object, const std::set<std::string>& allowed,
                         const std::set<std::string>& required, const std::string& format, const std::string& where,
                         std::vector<std::string>& errors) {
  for (const auto& [key, value] : object.items()) {
    if (!allowed.count(key)) errors.push_back(where + ": \"" + key + "\" is not a field of " + format);
  }
  for (const std::string& key : required) {
    if (!object.contains(key)) errors.push_back(where + ": \"" + key + "\" is missing");
  }
}
