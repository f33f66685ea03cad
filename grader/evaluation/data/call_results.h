#pragma once

// The results of a "call" test as the driver wrote them: one per call, a value or a message.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace grader {

struct call_result {
  bool threw = false;
  std::string message;   // what() when it threw
  nlohmann::json value;  // otherwise
};

// Assumes read_output validated the shape.
inline std::vector<call_result> call_results(const nlohmann::json& doc) {
  std::vector<call_result> out;
  for (const auto& r : doc.at("results")) {
    call_result c;
    if (r.contains("threw")) {
      c.threw = true;
      c.message = r["threw"].get<std::string>().substr(0, 500);  // what() of the task code, shortened
    } else {
      c.value = r["value"];
    }
    out.push_back(std::move(c));
  }
  return out;
}

// The argument list of call i.
inline const nlohmann::json& call_args(const nlohmann::json& input, size_t i) {
  return input.contains("calls") ? input["calls"].at(i) : input.at("args");
}

// "get_model_matrix(20)": the call as a student reads it (long arguments shortened).
std::string show_call(const nlohmann::json& input, size_t i);

// A value as JSON, at most `limit` characters.
inline std::string short_dump(const nlohmann::json& j, size_t limit = 80) {
  std::string s = j.dump();
  return s.size() > limit ? s.substr(0, limit - 3) + "..." : s;
}

}  // namespace grader
