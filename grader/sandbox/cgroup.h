#pragma once

// A control group per sandboxed run (sandbox.h): it bounds the memory of all the run's processes
// together (tmpfs and memfd pages included: they are charged to the writer's group) and their
// number, tells whether its memory limit killed one of them, and kills whatever is left in it when
// it is removed. cgroup v2 when its memory and pids controllers can be used under the grader's own
// group, else cgroup v1's memory and pids hierarchies; none when neither can be written (a
// container without writable cgroups, or not root): then only the per-process rlimits hold.
// $GRADER_CGROUP=none turns them off.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace grader {

enum class cgroup_kind { none, v1, v2 };

struct cgroup_limits {
  std::uint64_t memory = 0;  // bytes, every process of the run together; 0: none
  int processes = 0;         // at once; 0: none
};

class run_cgroup {
 public:
  // What this machine offers (probed once) and, when none, why.
  static cgroup_kind available();
  static std::string unavailable_reason();
  // "cgroup v2", "cgroup v1" or "rlimits only"
  static std::string kind_name();

  // A fresh group with these limits; throws std::runtime_error when it cannot be made.
  explicit run_cgroup(const cgroup_limits& limits);
  ~run_cgroup();  // kills every process left in it and removes it
  run_cgroup(const run_cgroup&) = delete;
  run_cgroup& operator=(const run_cgroup&) = delete;

  // Its cgroup.procs files, open for writing (close-on-exec): a child writes "0" into each
  // before exec, and it and all it starts are in the group.
  const std::vector<int>& join_fds() const { return join_fds_; }
  // The processes its memory limit killed so far.
  long memory_kills() const;
  // The file that counts them ("oom_kill <n>": memory.events in v2, memory.oom_control in v1).
  std::filesystem::path memory_events() const;
  // SIGKILL to every process in it until none is left (at most about 3 s).
  void kill_all() const;

 private:
  std::vector<std::filesystem::path> dirs_;  // v2: one; v1: memory's, pids'
  std::vector<int> join_fds_;
};

// The "oom_kill <n>" count of such a file's text (0 when there is none).
long oom_kills_in(const std::string& events);

}  // namespace grader
