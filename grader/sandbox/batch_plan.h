#pragma once

// What the grader and its runner (grader/sandbox/runner.cpp) exchange through a batch's folder,
// which the runner reaches as its fd 3 and no test can reach at all:
//   plan.json              {"argv": [...], "input": "/job/input.json", "out": "/job/out",
//                           "scratch": ["/job", "/tmp"], "memory_events": "/run/memory.events",
//                           "tests": [{"name", "limits", "env"}]}
//   <name>/input.json      a test's input, copied to "input" for its run
//   <name>/out/            its outputs, copied from "out" once its processes are gone
//   <name>/stdout, stderr  what it printed (as much as was captured)
//   <name>/outcome.json    the rest of its process_result and the clean-up's notes; written last

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "process.h"

namespace grader {

struct batch_test {
  std::string name;
  process_limits limits;
  std::vector<std::string> env;  // on top of the runner's own environment
};

struct batch_plan {
  std::vector<std::string> argv;
  std::string input, out;            // where a test's input and output folder are, for its run
  std::vector<std::string> scratch;  // writable folders, emptied after each test
  std::string memory_events;         // the sandbox cgroup's memory-kill count (cgroup.h), when readable
  std::vector<batch_test> tests;
};

nlohmann::json plan_json(const batch_plan& plan);
batch_plan plan_from(const nlohmann::json& j);

// outcome.json: a result without its captured output (stdout and stderr are files of their own).
nlohmann::json outcome_json(const process_result& r, const std::string& notes);
process_result result_from(const nlohmann::json& j, std::string& notes);

}  // namespace grader
