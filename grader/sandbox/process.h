#pragma once

// A child process with resource limits and captured output: the mechanism under the sandbox
// (sandbox.h decides what runs; this file runs it). Limits are set in the child between fork()
// and exec(), so they hold for everything the command starts.

#include <cstdint>
#include <string>
#include <vector>

namespace grader {

class landlock_ruleset;

struct process_limits {
  double wall_s = 0;                // 0: none. On expiry the whole process group is killed.
  double cpu_s = 0;                 // RLIMIT_CPU (rounded up to whole seconds); 0: none
  std::uint64_t address_space = 0;  // RLIMIT_AS in bytes; 0: none
  std::uint64_t file_size = 0;      // RLIMIT_FSIZE in bytes; 0: none
  int processes = 0;                // RLIMIT_NPROC; 0: none
  // Every process of a sandboxed run together (its cgroup, cgroup.h): resident memory, tmpfs
  // pages included, in bytes; 0: none. Where there is no cgroup, only the limits above hold.
  std::uint64_t memory = 0;
  std::size_t capture_bytes = 64 * 1024;                  // kept of stdout and of stderr, each
  std::uint64_t output_kill_bytes = 16ull * 1024 * 1024;  // stdout + stderr beyond this: killed
};

struct process_spec {
  std::vector<std::string> argv;  // argv[0] is an absolute path (no PATH search)
  std::vector<std::string> env;   // the complete environment, "NAME=value"
  std::string cwd;                // empty: inherited
  process_limits limits;
  int uid = -1, gid = -1;  // switch to these (needs root); -1: keep
  enum class network { allowed, unix_and_netlink, none } sockets = network::allowed;  // seccomp filter on socket()
  bool no_shared_state = false;  // seccomp: no SysV IPC, message queues or keyrings (they outlive the process)
  const landlock_ruleset* landlock = nullptr;  // applied in the child when set (the start fails if refused)
  int pass_fd = -1;  // given to the command as its fd 3; every other descriptor above 2 is closed on exec
  std::vector<int> cgroup_fds;  // cgroup.procs files the child joins before exec (cgroup.h)
  bool oom_first = false;  // the kernel's out-of-memory killer takes it (and what it starts) before the others
};

struct process_result {
  bool started = false;
  std::string start_error;  // why it could not start (fork, exec)
  bool exited = false;      // normal exit, with exit_code
  int exit_code = 0;
  int signal = 0;                              // the signal that ended it, when it did not exit
  bool wall_timeout = false;                   // killed by us: the wall-clock limit
  bool output_flood = false;                   // killed by us: printed more than output_kill_bytes
  bool memory_killed = false;                  // a process of it was killed by its cgroup's memory limit
  std::string out, err;                        // the first capture_bytes of each
  std::uint64_t out_bytes = 0, err_bytes = 0;  // how much it printed in all
  double wall_s = 0, cpu_s = 0;
  long max_rss_kb = 0;
};

process_result run_process(const process_spec& spec);

// The processes of this user that /proc shows (all of them, or a pid namespace's).
int processes_of_current_user();

// "SIGSEGV (segmentation fault)"
std::string signal_name(int signal);

}  // namespace grader
