#pragma once

// Running untrusted code: under bubblewrap when it works (a fresh mount, pid, network, IPC and
// user namespace; /usr read-only; only the listed folders visible), else with rlimits, a private
// temporary folder, Landlock when the kernel has it (only /usr, the listed folders and a few
// files reachable) and, when the grader runs as root, a throwaway user id. Both modes apply the
// same limits and the same seccomp filter on sockets. The mode that ran is recorded in the results.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "process.h"

namespace grader {

enum class sandbox_mode { bubblewrap, rlimits };

struct sandbox_mount {
  std::filesystem::path host;
  std::string inside;  // absolute path in the sandbox (bubblewrap mode)
  bool writable = false;
  // > 0: bubblewrap mode only, a fresh writable tmpfs of this many bytes at `inside` instead of
  // `host` (which is unused): what is written there is bounded, and gone with the sandbox.
  std::uint64_t tmpfs_bytes = 0;
};

// The size of the sandbox's /tmp (a tmpfs, in bubblewrap mode).
constexpr std::uint64_t sandbox_tmp_bytes = 64ull << 20;

struct sandbox_request {
  std::vector<std::string> argv;  // paths in it as returned by sandbox::visible()
  std::vector<sandbox_mount> mounts;
  std::string cwd;  // a mount's inside path (or empty: the private temporary folder)
  process_limits limits;
  std::vector<std::string> env;  // "NAME=value" on top of the minimal environment
  // A writable folder the command reaches through its fd 3 only, never by a path (the grader's
  // runner keeps each test's outputs there, out of the later tests' reach: runner.cpp).
  std::filesystem::path fd_folder;
  // Bubblewrap mode, with a cgroup: where the command finds its cgroup's memory-kill count
  // (cgroup.h, read-only), for a runner that tells its tests apart (runner.cpp); empty: nowhere.
  std::string memory_events_inside;
};

// What happened, classified for the feedback.
struct sandbox_outcome {
  enum class kind { ok, exit_status, crashed, timed_out, cpu_limit, memory_limit, output_limit, not_started };
  kind what = kind::not_started;
  int exit_code = 0;
  int signal = 0;
  std::string out, err;  // captured (capped)
  bool out_truncated = false, err_truncated = false;
  double wall_s = 0, cpu_s = 0;
  std::string detail;  // the limit that was hit, or why it did not start

  bool ok() const { return what == kind::ok; }
  // One sentence for a student: "ran out of time: killed after 10.0 s (wall clock)".
  std::string describe() const;
  // describe() ended as a sentence: with a full stop, unless it ends with a question mark.
  std::string sentence() const;
};

// What a finished run means for the feedback, from the process's result and the limits it had.
// signal_in_status: status 128 + s is taken for signal s, as bubblewrap reports a command's signal.
sandbox_outcome outcome_of(const process_result& r, const process_limits& limits, bool signal_in_status);

class sandbox {
 public:
  // Probes bubblewrap once (a trivial command); $GRADER_SANDBOX=rlimits forces the fallback.
  static const sandbox& instance();
  // Why instance() is in rlimits mode (empty when it is not).
  static std::string fallback_reason();
  // rlimits mode: with Landlock's file-system isolation when the kernel offers it and
  // use_landlock is set.
  explicit sandbox(sandbox_mode mode, bool use_landlock = true);

  sandbox_mode mode() const { return mode_; }
  bool landlock() const { return landlock_; }
  // "bubblewrap", "rlimits+landlock" or "rlimits"
  std::string mode_name() const;
  // Which limits bound a run's processes together: "cgroup v2", "cgroup v1" or "rlimits only"
  // (each process on its own; cgroup.h). The same for every mode.
  static std::string limits_name();
  // Where the command sees a mounted path: its inside path under bubblewrap, the host path otherwise.
  std::string visible(const sandbox_mount& mount) const;

  // Writable mounts are handed over to the user id the command runs as (when the grader is root:
  // nobody under bubblewrap, a throwaway id in rlimits mode), and back to the grader's own user
  // after the run, with no write permission left for group or others. Read-only mounts and the
  // folders above them must be readable by that user.
  sandbox_outcome run(const sandbox_request& request) const;

 private:
  sandbox_mode mode_;
  bool landlock_ = false;
};

}  // namespace grader
