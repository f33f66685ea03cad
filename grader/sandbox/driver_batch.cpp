#include "driver_batch.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>

#include "common/atomic_file.h"
#include "batch_plan.h"
#include "common/temp_dir.h"

namespace grader {
namespace fs = std::filesystem;

fs::path runner_program() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  const fs::path runner = self.parent_path() / "grader_runner";
  return !error && ::access(runner.c_str(), X_OK) == 0 ? runner : fs::path();
}

namespace {

// The sandbox of the batch; the runner writes each job's results into <root>/<name>/. Nothing of
// the host is writable in it: /job (the input, the output folder) and /tmp are tmpfs folders of a
// stated size, and one cgroup bounds the memory and processes of the runner and the test it runs.
sandbox_outcome run_batch(const fs::path& driver, const fs::path& runner, const fs::path& root,
               const std::vector<batch_job>& jobs, const sandbox& box) {
  sandbox_mount job{"", "/job", true};
  job.tmpfs_bytes = sandbox_job_bytes;
  const sandbox_mount binary{driver, "/job/driver", false};
  const sandbox_mount program{runner, "/runner", false};
  batch_plan plan;
  plan.argv = {binary.inside, "/job/input.json", "/job/out"};
  plan.input = "/job/input.json";
  plan.out = "/job/out";
  plan.scratch = {"/job", "/tmp"};
  plan.memory_events = "/run/memory.events";
  sandbox_request request;
  request.limits.capture_bytes = 64 * 1024;
  request.limits.wall_s = 10;
  for (const batch_job& j : jobs) {
    make_folder(root / j.name);
    write_file_atomic(root / j.name / "input.json", j.input.dump(1));
    const batch_test t{j.name, run_limits(j.limits), run_env(j.limits)};
    request.limits.wall_s += t.limits.wall_s + 1;
    // The group's limits are a test's: the runner is the only other process between tests.
    request.limits.memory = std::max(request.limits.memory, t.limits.memory);
    request.limits.processes = std::max(request.limits.processes, t.limits.processes);
    plan.tests.push_back(t);
  }
  write_file_atomic(root / "plan.json", plan_json(plan).dump());
  request.argv = {program.inside, "plan.json"};
  request.mounts = {job, binary, program};  // the driver's mount point inside /job's
  request.cwd = job.inside;
  request.fd_folder = root;
  request.memory_events_inside = plan.memory_events;
  return box.run(request);
}

// The jobs whose results the runner wrote in full.
void collect(const fs::path& root, const std::vector<batch_job>& jobs, const std::vector<size_t>& which,
             std::vector<driver_run>& runs, std::vector<bool>& done) {
  for (size_t k : which) {
    const fs::path dir = root / jobs[k].name;
    std::error_code error;
    if (!fs::exists(dir / "outcome.json", error)) continue;
    try {
      process_result r = result_from(nlohmann::json::parse(read_file(dir / "outcome.json")), runs[k].notes);
      r.out = read_file(dir / "stdout");
      r.err = read_file(dir / "stderr");
      runs[k].outcome = outcome_of(r, run_limits(jobs[k].limits), true);
      runs[k].in_batch = done[k] = true;
    } catch (const std::exception&) {
      runs[k] = driver_run{};
    }
  }
}

}  // namespace

std::vector<driver_run> run_driver_batch(const fs::path& driver, const fs::path& root,
                                         const std::vector<batch_job>& jobs, const sandbox& box) {
  std::vector<driver_run> runs(jobs.size());
  std::vector<bool> done(jobs.size(), false);
  make_folder(root);
  const fs::path runner = runner_program();
  if (box.mode() != sandbox_mode::bubblewrap || runner.empty()) {
    for (size_t k = 0; k < jobs.size(); ++k) {
      runs[k] = run_driver(driver, jobs[k].input, root / jobs[k].name, jobs[k].limits, box);
    }
    return runs;
  }
  sandbox_outcome last;  // of the last batch
  const auto batch = [&](const std::vector<size_t>& which) {
    std::vector<batch_job> some;
    for (size_t k : which) {
      std::error_code error;
      fs::remove_all(root / jobs[k].name, error);  // whatever a stopped batch left of it
      some.push_back(jobs[k]);
    }
    try {
      last = run_batch(driver, runner, root, some, box);
    } catch (const std::exception& e) {
      last = sandbox_outcome{};  // nothing was delivered
      last.detail = e.what();
    }
    collect(root, jobs, which, runs, done);
  };
  const char* switched = std::getenv("GRADER_BATCH");
  std::vector<size_t> all;
  for (size_t k = 0; k < jobs.size(); ++k) all.push_back(k);
  if (!(switched && std::string(switched) == "0") && jobs.size() > 1) batch(all);
  // What the batch did not finish, and every job with GRADER_BATCH=0: one sandbox each, still
  // through the runner (the output folder a tmpfs of a stated size).
  for (size_t k = 0; k < jobs.size(); ++k) {
    if (done[k]) continue;
    batch({k});
    if (done[k]) {
      runs[k].in_batch = false;
      continue;
    }
    if (last.what == sandbox_outcome::kind::not_started) {
      runs[k].outcome = last;  // the sandbox did not start: the grader's failure, not the run's
      continue;
    }
    runs[k].outcome.what = sandbox_outcome::kind::crashed;
    runs[k].outcome.detail =
        "it stopped the sandbox's test runner (killed it, or left processes that could not be ended)";
  }
  return runs;
}

}  // namespace grader
