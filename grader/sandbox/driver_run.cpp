#include "driver_run.h"

#include <algorithm>

#include "common/atomic_file.h"
#include "output_folder.h"
#include "common/temp_dir.h"

namespace grader {
namespace fs = std::filesystem;

process_limits run_limits(const driver_limits& limits) {
  process_limits l;
  l.cpu_s = limits.time_limit_s;
  l.wall_s = std::max(2 * limits.time_limit_s, limits.time_limit_s + 2);
  l.address_space = limits.sanitize ? 0 : 1ull << 30;  // filling 1 GiB takes this machine ~3 s of CPU
  l.file_size = 64ull << 20;
  l.processes = 32;
  // All its processes together (cgroup.h); the sanitizers' shadow memory needs more.
  l.memory = limits.sanitize ? 3ull << 30 : 1ull << 30;
  l.capture_bytes = 64 * 1024;
  l.output_kill_bytes = 16ull << 20;
  return l;
}

std::vector<std::string> run_env(const driver_limits& limits) {
  // The sanitizers reserve terabytes of address space, so RLIMIT_AS cannot bound them: their own
  // RSS limit does (an unbounded allocation aborts at 2 GiB).
  if (limits.sanitize) return {"ASAN_OPTIONS=hard_rss_limit_mb=2048:detect_leaks=0"};
  return {};
}

nlohmann::json driver_input(const nlohmann::json& input, const std::string& id) {
  nlohmann::json with_id = input.is_object() ? input : nlohmann::json{{"value", input}};
  with_id["id"] = id;
  return with_id;
}

driver_run run_driver(const fs::path& driver, const nlohmann::json& input, const fs::path& job_dir,
                      const driver_limits& limits, const sandbox& box) {
  make_folder(job_dir);
  const fs::path out = job_dir / "out";
  make_folder(out);
  write_file_atomic(job_dir / "input.json", input.dump(1));
  const sandbox_mount binary{driver, "/job/driver", false};
  const sandbox_mount input_file{job_dir / "input.json", "/job/input.json", false};
  const sandbox_mount out_dir{out, "/job/out", true};
  sandbox_request request;
  request.argv = {box.visible(binary), box.visible(input_file), box.visible(out_dir)};
  request.mounts = {binary, input_file, out_dir};
  request.cwd = out_dir.inside;
  request.limits = run_limits(limits);
  request.env = run_env(limits);
  driver_run run;
  run.outcome = box.run(request);

  run.notes = keep_regular_files(out);
  return run;
}

}  // namespace grader
