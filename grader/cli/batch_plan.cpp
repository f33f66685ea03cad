#include "batch_plan.h"

namespace grader {

using nlohmann::json;

namespace {

json limits_json(const process_limits& l) {
  return {{"wall_s", l.wall_s},         {"cpu_s", l.cpu_s},
          {"address_space", l.address_space}, {"file_size", l.file_size},
          {"processes", l.processes},   {"capture_bytes", l.capture_bytes},
          {"output_kill_bytes", l.output_kill_bytes}};
}

process_limits limits_from(const json& j) {
  process_limits l;
  l.wall_s = j.at("wall_s");
  l.cpu_s = j.at("cpu_s");
  l.address_space = j.at("address_space");
  l.file_size = j.at("file_size");
  l.processes = j.at("processes");
  l.capture_bytes = j.at("capture_bytes");
  l.output_kill_bytes = j.at("output_kill_bytes");
  return l;
}

}  // namespace

json plan_json(const batch_plan& plan) {
  json tests = json::array();
  for (const batch_test& t : plan.tests) tests.push_back({{"name", t.name}, {"limits", limits_json(t.limits)}, {"env", t.env}});
  return {{"argv", plan.argv}, {"input", plan.input}, {"out", plan.out}, {"scratch", plan.scratch}, {"tests", tests}};
}

batch_plan plan_from(const json& j) {
  batch_plan plan;
  plan.argv = j.at("argv").get<std::vector<std::string>>();
  plan.input = j.at("input");
  plan.out = j.at("out");
  plan.scratch = j.at("scratch").get<std::vector<std::string>>();
  for (const json& t : j.at("tests"))
    plan.tests.push_back({t.at("name"), limits_from(t.at("limits")), t.at("env").get<std::vector<std::string>>()});
  return plan;
}

json outcome_json(const process_result& r, const std::string& notes) {
  return {{"started", r.started},     {"start_error", r.start_error}, {"exited", r.exited},
          {"exit_code", r.exit_code}, {"signal", r.signal},           {"wall_timeout", r.wall_timeout},
          {"output_flood", r.output_flood}, {"out_bytes", r.out_bytes},   {"err_bytes", r.err_bytes},
          {"wall_s", r.wall_s},       {"cpu_s", r.cpu_s},             {"max_rss_kb", r.max_rss_kb},
          {"notes", notes}};
}

process_result result_from(const json& j, std::string& notes) {
  process_result r;
  r.started = j.at("started");
  r.start_error = j.at("start_error");
  r.exited = j.at("exited");
  r.exit_code = j.at("exit_code");
  r.signal = j.at("signal");
  r.wall_timeout = j.at("wall_timeout");
  r.output_flood = j.at("output_flood");
  r.out_bytes = j.at("out_bytes");
  r.err_bytes = j.at("err_bytes");
  r.wall_s = j.at("wall_s");
  r.cpu_s = j.at("cpu_s");
  r.max_rss_kb = j.at("max_rss_kb");
  notes = j.at("notes");
  return r;
}

}  // namespace grader
