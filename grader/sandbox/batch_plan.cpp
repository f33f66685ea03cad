#include "batch_plan.h"

namespace grader {

using nlohmann::json;

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(process_limits, wall_s, cpu_s, address_space, file_size, processes, memory, capture_bytes,
                                   output_kill_bytes)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(batch_test, name, limits, env)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(batch_plan, argv, input, out, scratch, memory_events, tests)
// Without out and err, which are files of their own.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(process_result, started, start_error, exited, exit_code, signal, wall_timeout,
                                   output_flood, memory_killed, out_bytes, err_bytes, wall_s, cpu_s, max_rss_kb)

json plan_json(const batch_plan& plan) { return plan; }

batch_plan plan_from(const json& j) { return j.get<batch_plan>(); }

json outcome_json(const process_result& r, const std::string& notes) {
  json j = r;
  j["notes"] = notes;
  return j;
}

process_result result_from(const json& j, std::string& notes) {
  notes = j.at("notes");
  return j.get<process_result>();
}

}  // namespace grader
