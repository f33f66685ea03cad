#include "driver_batch.h"

#include <unistd.h>

#include <cstdlib>

#include "atomic_file.h"
#include "batch_plan.h"
#include "temp_dir.h"

namespace grader {
namespace fs = std::filesystem;

fs::path runner_program() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  const fs::path runner = self.parent_path() / "grader_runner";
  return !error && ::access(runner.c_str(), X_OK) == 0 ? runner : fs::path();
}

namespace {

// The sandbox of the batch; the runner writes each job's results into <root>/<name>/.
void run_batch(const fs::path& driver, const fs::path& runner, const fs::path& root,
               const std::vector<batch_job>& jobs, const sandbox& box) {
  const fs::path scratch = root / "box";
  make_folder(scratch);
  const sandbox_mount job{scratch, "/job", true};
  const sandbox_mount binary{driver, "/job/driver", false};
  const sandbox_mount program{runner, "/runner", false};
  batch_plan plan;
  plan.argv = {binary.inside, "/job/input.json", "/job/out"};
  plan.input = "/job/input.json";
  plan.out = "/job/out";
  plan.scratch = {"/job", "/tmp"};
  sandbox_request request;
  request.limits.capture_bytes = 64 * 1024;
  request.limits.wall_s = 10;
  for (const batch_job& j : jobs) {
    make_folder(root / j.name);
    write_file_atomic(root / j.name / "input.json", j.input.dump(1));
    const batch_test t{j.name, run_limits(j.limits), run_env(j.limits)};
    request.limits.wall_s += t.limits.wall_s + 1;
    plan.tests.push_back(t);
  }
  write_file_atomic(root / "plan.json", plan_json(plan).dump());
  request.argv = {program.inside, "plan.json"};
  request.mounts = {job, binary, program};  // the driver's mount point inside /job's
  request.cwd = job.inside;
  request.fd_folder = root;
  box.run(request);
  std::error_code error;
  fs::remove_all(scratch, error);
}

}  // namespace

std::vector<driver_run> run_driver_batch(const fs::path& driver, const fs::path& root,
                                         const std::vector<batch_job>& jobs, const sandbox& box) {
  std::vector<driver_run> runs(jobs.size());
  std::vector<bool> done(jobs.size(), false);
  make_folder(root);
  const fs::path runner = runner_program();
  const char* switched = std::getenv("GRADER_BATCH");
  const bool wanted = !(switched && std::string(switched) == "0");
  if (wanted && box.mode() == sandbox_mode::bubblewrap && !runner.empty() && jobs.size() > 1) {
    try {
      run_batch(driver, runner, root, jobs, box);
    } catch (const std::exception&) {
      // nothing was delivered: every job runs on its own below
    }
    for (size_t k = 0; k < jobs.size(); ++k) {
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
  for (size_t k = 0; k < jobs.size(); ++k) {
    if (done[k]) continue;
    std::error_code error;
    fs::remove_all(root / jobs[k].name, error);  // whatever a stopped batch left of it
    runs[k] = run_driver(driver, jobs[k].input, root / jobs[k].name, jobs[k].limits, box);
  }
  return runs;
}

}  // namespace grader
