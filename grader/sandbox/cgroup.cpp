#include "cgroup.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace grader {
namespace fs = std::filesystem;

namespace {

bool write_text(const fs::path& file, const std::string& text) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::write(fd, text.data(), text.size()) == ssize_t(text.size());
  ::close(fd);
  return ok;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool has_word(const std::string& text, const std::string& word) {
  std::istringstream words(text);
  for (std::string w; words >> w;) {
    if (w == word) return true;
  }
  return false;
}

// Where a hierarchy is mounted ("cgroup2", or a v1 controller's name) and the grader's group in
// it; the folder the grader's groups go into: its own group's, or the mount's root when that
// folder is not there (a container that shows its own group as the root).
fs::path own_group(const std::string& controller) {
  fs::path mount;
  std::ifstream mounts("/proc/self/mounts");
  for (std::string line; std::getline(mounts, line);) {
    std::istringstream fields(line);
    std::string device, point, type, options;
    fields >> device >> point >> type >> options;
    for (char& c : options) c = c == ',' ? ' ' : c;
    if (controller == "cgroup2" ? type == "cgroup2" : type == "cgroup" && has_word(options, controller)) {
      mount = point;
      break;
    }
  }
  if (mount.empty()) return {};
  std::ifstream groups("/proc/self/cgroup");
  for (std::string line; std::getline(groups, line);) {
    const size_t first = line.find(':'), second = line.find(':', first + 1);
    if (first == std::string::npos || second == std::string::npos) continue;
    std::string list = line.substr(first + 1, second - first - 1);
    for (char& c : list) c = c == ',' ? ' ' : c;
    if (controller == "cgroup2" ? line.compare(0, 3, "0::") == 0 : has_word(list, controller)) {
      const fs::path own = mount / fs::path(line.substr(second + 1)).relative_path();
      std::error_code error;
      return fs::is_directory(own, error) ? own : mount;
    }
  }
  return mount;
}

struct probed {
  cgroup_kind kind = cgroup_kind::none;
  fs::path v2, memory, pids;
  std::string reason;
};

std::atomic<unsigned> counter{0};

std::string fresh_name() { return "grader-" + std::to_string(::getpid()) + "-" + std::to_string(counter++); }

bool can_make_group_in(const fs::path& base) {
  const fs::path probe = base / fresh_name();
  if (::mkdir(probe.c_str(), 0755) != 0) return false;
  return ::rmdir(probe.c_str()) == 0;
}

// Groups of a grader that was killed before it could remove them (their processes are gone with
// its sandboxes, or are killed now).
void remove_stale(const fs::path& base) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(base, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("grader-", 0) != 0) continue;
    const pid_t owner = pid_t(std::atol(name.c_str() + 7));
    if (owner <= 0 || ::kill(owner, 0) == 0 || errno != ESRCH) continue;
    std::istringstream pids(read_text(entry.path() / "cgroup.procs"));
    for (pid_t pid; pids >> pid;) ::kill(pid, SIGKILL);
    ::rmdir(entry.path().c_str());
  }
}

probed probe() {
  probed p;
  if (const char* forced = std::getenv("GRADER_CGROUP"); forced && std::string(forced) == "none") {
    p.reason = "$GRADER_CGROUP=none";
    return p;
  }
  if (::geteuid() != 0) {
    p.reason = "the grader is not root, and cannot make groups";
    return p;
  }
  p.v2 = own_group("cgroup2");
  if (!p.v2.empty()) {
    const std::string controllers = read_text(p.v2 / "cgroup.controllers");
    if (has_word(controllers, "memory") && has_word(controllers, "pids")) {
      const std::string enabled = read_text(p.v2 / "cgroup.subtree_control");
      if ((has_word(enabled, "memory") && has_word(enabled, "pids")) ||
          write_text(p.v2 / "cgroup.subtree_control", "+memory +pids")) {
        if (can_make_group_in(p.v2)) {
          remove_stale(p.v2);
          p.kind = cgroup_kind::v2;
          return p;
        }
      }
    }
  }
  p.memory = own_group("memory");
  p.pids = own_group("pids");
  if (!p.memory.empty() && !p.pids.empty() && can_make_group_in(p.memory) && can_make_group_in(p.pids)) {
    remove_stale(p.memory);
    remove_stale(p.pids);
    p.kind = cgroup_kind::v1;
    return p;
  }
  p.reason = "no writable cgroup v2 with the memory and pids controllers, nor cgroup v1 memory and pids hierarchies";
  return p;
}

const probed& machine() {
  static const probed p = probe();
  return p;
}

std::string text_of(std::uint64_t n) { return std::to_string(n); }

}  // namespace

long oom_kills_in(const std::string& events) {
  std::istringstream lines(events);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("oom_kill ", 0) == 0) return std::atol(line.c_str() + 9);
  }
  return 0;
}

cgroup_kind run_cgroup::available() { return machine().kind; }

std::string run_cgroup::unavailable_reason() { return machine().reason; }

std::string run_cgroup::kind_name() {
  switch (available()) {
    case cgroup_kind::v2:
      return "cgroup v2";
    case cgroup_kind::v1:
      return "cgroup v1";
    case cgroup_kind::none:
      break;
  }
  return "rlimits only";
}

run_cgroup::run_cgroup(const cgroup_limits& limits) {
  const probed& m = machine();
  if (m.kind == cgroup_kind::none) throw std::runtime_error("no cgroups: " + m.reason);
  const std::string name = fresh_name();
  const auto make = [&](const fs::path& base) {
    const fs::path dir = base / name;
    if (::mkdir(dir.c_str(), 0755) != 0) {
      throw std::runtime_error("cannot create the cgroup " + dir.string() + ": " + std::strerror(errno));
    }
    dirs_.push_back(dir);
    return dir;
  };
  const auto set = [this](const fs::path& file, const std::string& value) {
    if (!write_text(file, value)) {
      throw std::runtime_error("cannot set " + file.string() + " to " + value + ": " + std::strerror(errno));
    }
  };
  try {
    if (m.kind == cgroup_kind::v2) {
      const fs::path dir = make(m.v2);
      if (limits.memory > 0) {
        set(dir / "memory.max", text_of(limits.memory));
        write_text(dir / "memory.swap.max", "0");  // absent without swap accounting
      }
      if (limits.processes > 0) set(dir / "pids.max", std::to_string(limits.processes));
    } else {
      const fs::path memory = make(m.memory);
      if (limits.memory > 0) {
        set(memory / "memory.limit_in_bytes", text_of(limits.memory));
        write_text(memory / "memory.memsw.limit_in_bytes", text_of(limits.memory));  // absent without swap accounting
      }
      const fs::path pids = make(m.pids);
      if (limits.processes > 0) set(pids / "pids.max", std::to_string(limits.processes));
    }
    for (const fs::path& dir : dirs_) {
      const int fd = ::open((dir / "cgroup.procs").c_str(), O_WRONLY | O_CLOEXEC);
      if (fd < 0) throw std::runtime_error("cannot open " + (dir / "cgroup.procs").string());
      join_fds_.push_back(fd);
    }
  } catch (...) {
    for (int fd : join_fds_) ::close(fd);
    for (const fs::path& dir : dirs_) ::rmdir(dir.c_str());
    throw;
  }
}

fs::path run_cgroup::memory_events() const {
  return dirs_.front() / (available() == cgroup_kind::v2 ? "memory.events" : "memory.oom_control");
}

long run_cgroup::memory_kills() const { return oom_kills_in(read_text(memory_events())); }

void run_cgroup::kill_all() const {
  if (available() == cgroup_kind::v2) write_text(dirs_.front() / "cgroup.kill", "1");  // Linux 5.14 and later
  for (int round = 0; round < 3000; ++round) {
    bool any = false;
    for (const fs::path& dir : dirs_) {
      std::istringstream pids(read_text(dir / "cgroup.procs"));
      for (pid_t pid; pids >> pid;) {
        ::kill(pid, SIGKILL);
        any = true;
      }
    }
    if (!any) return;
    ::usleep(1000);
  }
}

run_cgroup::~run_cgroup() {
  kill_all();
  for (int fd : join_fds_) ::close(fd);
  for (const fs::path& dir : dirs_) {
    // A process just killed may hold its group a moment longer.
    for (int round = 0; round < 1000 && ::rmdir(dir.c_str()) != 0 && errno == EBUSY; ++round) ::usleep(1000);
  }
}

}  // namespace grader
