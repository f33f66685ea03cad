// Batches of runs (driver_batch.h) against a "driver" that misbehaves on purpose
// (hostile_program.cpp): each run of a batch ends as it would in a sandbox of its own, with the
// same outcome and message, fails alone, and finds nothing of the runs before it.
#include <catch2/catch.hpp>
#include <filesystem>

#include "common/atomic_file.h"
#include "batch_test_support.h"
#include "sandbox/driver_batch.h"
#include "sandbox/sandbox.h"
#include "common/temp_dir.h"

namespace fs = std::filesystem;
using namespace batch_test;

namespace {


batch_job job(const std::string& name, const std::vector<std::string>& args, double time_limit_s = 1) {
  return hostile_job(name, args, time_limit_s);
}

// A sentence without the times in it, which differ from run to run; an endless loop may hit the
// wall-clock limit before the CPU limit on a busy machine.
std::string without_times(const grader::sandbox_outcome& o) {
  if (o.what == kind::timed_out || o.what == kind::cpu_limit) return "an endless loop";
  return o.describe();
}

}  // namespace

TEST_CASE("batch: a crash, an endless loop, an exit, a replaced output folder: that run alone, as alone, and a killed runner fails",
          "[batch]") {
  if (!bubblewrap_works()) {
    WARN("bubblewrap does not work here: no batches to test");
    return;
  }
  REQUIRE(!grader::runner_program().empty());
  // The endless ones with a short time limit; the rest with time to spare on a busy machine.
  const std::vector<batch_job> jobs = {
      job("0", {"output", "first.txt"}, 5), job("1", {"crash"}, 5),          job("2", {"output", "second.txt"}, 5),
      job("3", {"loop"}),                   job("4", {"exit", "3"}, 5),      job("5", {"abort"}, 5),
      job("6", {"fork"}),                   job("7", {"flood"}, 5),          job("8", {"huge-file"}, 5),
      job("9", {"output", "third.txt"}, 5), job("10", {"replace-out"}, 5), job("11", {"kill-parent"}, 5),
      job("12", {"output", "last.txt"}, 5)};
  grader::temp_dir dir("batch-test-");
  const std::vector<driver_run> batched =
      grader::run_driver_batch(HOSTILE_PROGRAM, dir.path() / "batch", jobs, sandbox::instance());
  REQUIRE(batched.size() == jobs.size());
  for (size_t k = 0; k < jobs.size(); ++k) {
    INFO("run " << k << ": " << jobs[k].input.dump() << ": " << batched[k].outcome.describe() << "\n"
                << batched[k].outcome.err);
    // The runner ran each until the run that killed it; the rest ran one sandbox each.
    CHECK(batched[k].in_batch == (k < 11));
    // A run that kills its runner kills it again in a sandbox of its own, and fails (below).
    if (k == 11) continue;
    const driver_run alone = grader::run_driver(HOSTILE_PROGRAM, jobs[k].input, dir.path() / "alone" / jobs[k].name,
                                                jobs[k].limits, sandbox::instance());
    CHECK(without_times(batched[k].outcome) == without_times(alone.outcome));
    if (without_times(alone.outcome) != "an endless loop") {
      CHECK(batched[k].outcome.what == alone.outcome.what);
      CHECK(batched[k].outcome.signal == alone.outcome.signal);
    }
    // (bubblewrap says status 128 + s for a signal s; the runner sees the signal itself)
    if (alone.outcome.signal == 0) CHECK(batched[k].outcome.exit_code == alone.outcome.exit_code);
    CHECK(batched[k].notes == alone.notes);
  }
  CHECK(batched[1].outcome.what == kind::crashed);
  CHECK((batched[3].outcome.what == kind::cpu_limit || batched[3].outcome.what == kind::timed_out));
  CHECK(batched[4].outcome.what == kind::exit_status);
  CHECK(batched[7].outcome.what == kind::output_limit);
  CHECK(batched[8].outcome.what == kind::output_limit);
  CHECK(batched[10].outcome.ok());
  CHECK(fs::is_empty(dir.path() / "batch" / "10" / "out"));  // the link's target is not copied
  CHECK(batched[11].outcome.what == kind::crashed);
  CHECK(batched[11].outcome.describe().find("stopped the sandbox's test runner") != std::string::npos);
  // Each run's outputs are in its own folder, and only there.
  for (const auto& [k, file] : std::vector<std::pair<int, std::string>>{
           {0, "first.txt"}, {2, "second.txt"}, {9, "third.txt"}, {12, "last.txt"}}) {
    INFO(file);
    CHECK(grader::read_file(dir.path() / "batch" / std::to_string(k) / "out" / file) == "ok\n");
    CHECK(std::distance(fs::directory_iterator(dir.path() / "batch" / std::to_string(k) / "out"),
                        fs::directory_iterator()) == 1);
  }
}

TEST_CASE("batch: a run finds nothing of the runs before it in the same sandbox", "[batch]") {
  if (!bubblewrap_works()) {
    WARN("bubblewrap does not work here: no batches to test");
    return;
  }
  // Each run looks for files in /tmp, /dev/shm, /job and its output folder, for processes, SysV
  // IPC, a message queue, a key and a folder holding plan.json behind any fd in /proc, then leaves
  // all of those behind, and a process writing /tmp/heartbeat.
  std::vector<batch_job> jobs;
  for (int k = 0; k < 4; ++k) jobs.push_back(job(std::to_string(k), {"leak"}, 5));
  grader::temp_dir dir("batch-test-");
  const std::vector<driver_run> runs = grader::run_driver_batch(HOSTILE_PROGRAM, dir.path(), jobs, sandbox::instance());
  for (size_t k = 0; k < runs.size(); ++k) {
    INFO("run " << k << ": " << runs[k].outcome.describe() << "\n" << runs[k].outcome.err);
    CHECK(runs[k].in_batch);
    CHECK(runs[k].outcome.ok());
    CHECK(fs::exists(dir.path() / std::to_string(k) / "out" / "trace"));  // its own, left behind
  }
}

TEST_CASE("batch: in the rlimits mode each run has a sandbox of its own", "[batch]") {
  const sandbox box(sandbox_mode::rlimits, false);
  grader::temp_dir dir("batch-test-");
  const std::vector<driver_run> runs =
      grader::run_driver_batch(HOSTILE_PROGRAM, dir.path(), {job("0", {"output", "a"}), job("1", {"exit", "4"})}, box);
  CHECK(!runs[0].in_batch);
  CHECK(runs[0].outcome.ok());
  CHECK(grader::read_file(dir.path() / "0" / "out" / "a") == "ok\n");
  CHECK(runs[1].outcome.what == kind::exit_status);
  CHECK(runs[1].outcome.exit_code == 4);
}
