#pragma once

// Landlock (Linux 5.13+, no privileges needed): the rlimits mode's file-system isolation when
// bubblewrap cannot run. A ruleset is prepared in the parent (the paths opened) and applied in the
// child between fork() and exec(): afterwards the command can reach only the listed paths (read
// and execute, or also write), whatever the file permissions say.

#include <cstdint>
#include <string>
#include <vector>

namespace grader {

struct landlock_rule {
  std::string path;  // a folder (with everything under it) or a single file
  bool writable = false;
};

class landlock_ruleset {
 public:
  // The kernel's Landlock ABI version; 0 when Landlock is not available (old kernel, disabled,
  // or refused by a container's seccomp profile).
  static int abi();

  // Paths that do not exist are left out.
  explicit landlock_ruleset(const std::vector<landlock_rule>& rules);
  ~landlock_ruleset();
  landlock_ruleset(const landlock_ruleset&) = delete;
  landlock_ruleset& operator=(const landlock_ruleset&) = delete;

  // In the child, after PR_SET_NO_NEW_PRIVS: async-signal-safe. False when the kernel refused.
  bool apply() const;

 private:
  struct entry {
    int fd;
    std::uint64_t access;
  };
  std::vector<entry> entries_;
  std::uint64_t handled_ = 0;
};

}  // namespace grader
