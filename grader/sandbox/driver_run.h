#pragma once

// One run of a driver (`<driver> <input.json> <out-dir>`, docs/instructors/grader.md) in the sandbox, with a
// test's limits; afterwards the output folder is cleaned of anything but regular files, so the
// trusted side never follows a link or opens a pipe the program left there.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sandbox.h"

namespace grader {

struct driver_limits {
  double time_limit_s = 10;
  bool sanitize = false;  // no address-space limit under the sanitizers
};
process_limits run_limits(const driver_limits& limits);
// What a run's environment adds to the sandbox's minimal one.
std::vector<std::string> run_env(const driver_limits& limits);

struct driver_run {
  sandbox_outcome outcome;
  std::string notes;      // what was removed from the output folder, if anything
  bool in_batch = false;  // run by a batch's runner (driver_batch.h), not in a sandbox of its own
};

// Writes input.json (and creates out/) in job_dir, runs the driver, cleans out/.
driver_run run_driver(const std::filesystem::path& driver, const nlohmann::json& input,
                      const std::filesystem::path& job_dir, const driver_limits& limits, const sandbox& box);

// The input a driver gets for a test: the test's input plus its id.
nlohmann::json driver_input(const nlohmann::json& input, const std::string& id);

}  // namespace grader
