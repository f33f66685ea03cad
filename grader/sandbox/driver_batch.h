#pragma once

// Many runs of one driver: in bubblewrap mode one sandbox runs them all, one after another, through
// the grader's runner (runner.cpp), which saves bubblewrap's start (about 20 ms of CPU a run on the
// course's machine) and leaves each run its own process, limits, outputs and a clean sandbox. The
// runs the runner did not finish (it stopped, or was stopped), and every run in rlimits mode, are
// run in a sandbox of their own, still through the runner (a run that stops the runner there too
// fails, as "crashed"); in rlimits mode, or without the runner, each is run_driver()'s. Either way
// a run's outcome is classified by the same code. $GRADER_BATCH=0 runs every one in a sandbox of
// its own.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "driver_run.h"
#include "sandbox.h"

namespace grader {

// The size of a runner's /job, a tmpfs holding a test's input and its output folder.
constexpr std::uint64_t sandbox_job_bytes = 128ull << 20;

struct batch_job {
  std::string name;  // its job folder, <root>/<name>/ (input.json, out/), as run_driver()'s
  nlohmann::json input;
  driver_limits limits;
};

// One driver_run per job; the outputs are in <root>/<name>/out. `root` must hold nothing else the
// jobs could tell apart from their own folders (it holds the runner's plan and its /job folder).
std::vector<driver_run> run_driver_batch(const std::filesystem::path& driver, const std::filesystem::path& root,
                                         const std::vector<batch_job>& jobs, const sandbox& box);

// build/bin/grader_runner beside the running program, or empty when there is none.
std::filesystem::path runner_program();

}  // namespace grader
