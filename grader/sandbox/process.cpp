#include "process.h"

#include <fcntl.h>
#include <grp.h>
#include <poll.h>
#include <signal.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>

#include "landlock.h"
#include "seccomp_filter.h"

namespace grader {

std::string signal_name(int signal) {
  const char* abbreviation = ::sigabbrev_np(signal);
  const char* description = ::sigdescr_np(signal);
  std::string name = abbreviation ? std::string("SIG") + abbreviation : "signal " + std::to_string(signal);
  if (description) name += std::string(" (") + description + ")";
  return name;
}

namespace {

using clock = std::chrono::steady_clock;

void set_limit(int resource, rlim_t soft, rlim_t hard) {
  rlimit limit{soft, hard};
  ::setrlimit(resource, &limit);
}

// The child's steps below run between fork and exec: only async-signal-safe calls, no
// allocation (the grader is multi-threaded).

// First: all it starts is in the group (and root may still join).
void join_cgroups_or_exit(const process_spec& spec, int status_fd) {
  for (int fd : spec.cgroup_fds) {
    if (::write(fd, "0", 1) != 1) {
      const char message[] = "cgroup:cannot join the run's cgroup";
      [[maybe_unused]] ssize_t ignored = ::write(status_fd, message, sizeof(message) - 1);
      ::_exit(127);
    }
  }
}

void make_first_for_oom_killer() {
  const int fd = ::open("/proc/self/oom_score_adj", O_WRONLY | O_CLOEXEC);
  if (fd >= 0) {
    [[maybe_unused]] ssize_t ignored = ::write(fd, "1000", 4);
    ::close(fd);
  }
}

// stdin from /dev/null, stdout and stderr to the pipes, pass_fd as fd 3; every other descriptor
// closes on exec. Returns the status pipe's descriptor (moved when it was fd 3).
int set_up_descriptors(int out_fd, int err_fd, int status_fd, int pass_fd) {
  const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (null_fd >= 0) ::dup2(null_fd, 0);
  ::dup2(out_fd, 1);
  ::dup2(err_fd, 2);
  if (pass_fd >= 0) {  // pass_fd is above 9 (see run_process); the status pipe must not be on fd 3
    if (status_fd == 3) status_fd = ::fcntl(3, F_DUPFD_CLOEXEC, 10);
    ::dup2(pass_fd, 3);
  }
  // Nothing else reaches the command: every other descriptor (one the grader inherited, one
  // another thread opened without O_CLOEXEC) closes on exec. The status pipe, close-on-exec
  // already, still works until then.
  const unsigned first_closed = pass_fd >= 0 ? 4 : 3;
  if (::close_range(first_closed, ~0u, CLOSE_RANGE_CLOEXEC) != 0) {  // a kernel before 5.11
    rlimit open_files{};
    const int top = ::getrlimit(RLIMIT_NOFILE, &open_files) == 0 && open_files.rlim_cur < (1u << 20)
                        ? int(open_files.rlim_cur)
                        : 1 << 20;
    for (int fd = int(first_closed); fd < top; ++fd) ::fcntl(fd, F_SETFD, FD_CLOEXEC);
  }
  return status_fd;
}

// Restore what a fresh process expects (the grader may block or ignore some signals).
void restore_default_signals() {
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  for (int s : {SIGPIPE, SIGINT, SIGTERM, SIGCHLD, SIGXFSZ, SIGXCPU}) ::signal(s, SIG_DFL);
}

void set_resource_limits(const process_limits& l) {
  set_limit(RLIMIT_CORE, 0, 0);
  if (l.cpu_s > 0) {
    const rlim_t seconds = rlim_t(std::ceil(l.cpu_s));
    set_limit(RLIMIT_CPU, seconds, seconds + 1);
  }
  if (l.address_space > 0) set_limit(RLIMIT_AS, l.address_space, l.address_space);
  if (l.file_size > 0) set_limit(RLIMIT_FSIZE, l.file_size, l.file_size);
  if (l.processes > 0) set_limit(RLIMIT_NPROC, rlim_t(l.processes), rlim_t(l.processes));
}

// Drops privileges, confines the process and execs the command; returns only on failure: the
// step that failed (errno tells why).
const char* confine_and_exec(const process_spec& spec, char* const* argv, char* const* envp,
                             const std::vector<sock_filter>& filter, const std::vector<sock_filter>& state_filter) {
  if (spec.gid >= 0 && (::setgroups(0, nullptr) != 0 || ::setgid(gid_t(spec.gid)) != 0)) return "setgid";
  if (spec.uid >= 0 && ::setuid(uid_t(spec.uid)) != 0) return "setuid";
  if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0) return "prctl";  // after setuid, which clears it
  if (!spec.cwd.empty() && ::chdir(spec.cwd.c_str()) != 0) return "chdir";
  if ((spec.landlock || !filter.empty()) && ::prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0) return "no_new_privs";
  if (spec.landlock && !spec.landlock->apply()) return "landlock";
  if (!install_filter(filter) || !install_filter(state_filter)) return "seccomp";
  ::execve(argv[0], argv, envp);
  return "exec";
}

// Report the step and errno to the parent through the close-on-exec status pipe.
[[noreturn]] void report_start_failure(int status_fd, const char* failed_step, int failed_errno) {
  char message[128];
  size_t n = 0;
  for (const char* c = failed_step; *c && n < 60; ++c) message[n++] = *c;
  message[n++] = ':';
  const char* reason = ::strerrordesc_np(failed_errno);
  for (const char* c = reason ? reason : "?"; *c && n < sizeof(message); ++c) message[n++] = *c;
  [[maybe_unused]] ssize_t ignored = ::write(status_fd, message, n);
  ::_exit(127);
}

[[noreturn]] void child(const process_spec& spec, char* const* argv, char* const* envp, int out_fd, int err_fd,
                        int status_fd, int pass_fd, const std::vector<sock_filter>& filter,
                        const std::vector<sock_filter>& state_filter) {
  ::setpgid(0, 0);
  join_cgroups_or_exit(spec, status_fd);
  if (spec.oom_first) make_first_for_oom_killer();
  status_fd = set_up_descriptors(out_fd, err_fd, status_fd, pass_fd);
  restore_default_signals();
  set_resource_limits(spec.limits);
  const char* failed_step = confine_and_exec(spec, argv, envp, filter, state_filter);
  report_start_failure(status_fd, failed_step, errno);
}

// The parent's side.

// For execve: pointers to the strings, then a null.
std::vector<char*> null_terminated(const std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (const std::string& s : strings) out.push_back(const_cast<char*>(s.c_str()));
  out.push_back(nullptr);
  return out;
}

struct pipes {
  int out[2], err[2], status[2];
};

// The three pipes, close-on-exec. On failure: the message, and none of them left open.
bool open_pipes(pipes& p, std::string& error) {
  if (::pipe2(p.out, O_CLOEXEC) != 0) {
    error = std::string("pipe: ") + std::strerror(errno);
    return false;
  }
  if (::pipe2(p.err, O_CLOEXEC) != 0) {
    error = std::string("pipe: ") + std::strerror(errno);
    ::close(p.out[0]);
    ::close(p.out[1]);
    return false;
  }
  if (::pipe2(p.status, O_CLOEXEC) != 0) {
    error = std::string("pipe: ") + std::strerror(errno);
    for (int fd : {p.out[0], p.out[1], p.err[0], p.err[1]}) ::close(fd);
    return false;
  }
  return true;
}

// Did exec succeed? The status pipe closes on exec (nothing read) or carries the failure, which
// this returns (empty: it started). Closes the pipe.
std::string start_failure(int status_fd) {
  char status_text[160];
  ssize_t status_n;
  do {
    status_n = ::read(status_fd, status_text, sizeof(status_text));
  } while (status_n < 0 && errno == EINTR);
  ::close(status_fd);
  return status_n > 0 ? std::string(status_text, size_t(status_n)) : std::string();
}

struct capture {
  int fd = -1;
  std::string* text = nullptr;
  std::uint64_t* total = nullptr;
};

// The started child as the parent follows it.
struct watched_child {
  pid_t pid = 0;
  bool killed = false;
  bool reaped = false;
  int status = 0;
  rusage usage{};
  std::optional<clock::time_point> drain_until;  // after the child exited: read what is left, briefly

  void kill_group() const {
    ::kill(-pid, SIGKILL);
    ::kill(pid, SIGKILL);
  }
};

// Reads what the poll found ready into its capture (up to capture_bytes kept); a pipe at its
// end is closed.
void read_ready(const pollfd* fds, int count, capture (&captures)[2], std::size_t capture_bytes) {
  char buffer[65536];
  for (int i = 0; i < count; ++i) {
    if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
    for (capture& c : captures) {
      if (c.fd != fds[i].fd) continue;
      const ssize_t n = ::read(c.fd, buffer, sizeof(buffer));
      if (n <= 0) {
        if (n < 0 && errno == EINTR) continue;
        ::close(c.fd);
        c.fd = -1;
        continue;
      }
      *c.total += std::uint64_t(n);
      if (c.text->size() < capture_bytes) {
        c.text->append(buffer, std::min(size_t(n), capture_bytes - c.text->size()));
      }
    }
  }
}

// Until the child is reaped and its pipes are drained (at most 200 ms after it exited): captures
// its output, and kills its group at the deadline or when it floods the pipes.
void follow(watched_child& w, capture (&captures)[2], clock::time_point deadline, const process_limits& limits,
            process_result& result) {
  while (true) {
    if (!w.reaped) {
      const pid_t done = ::wait4(w.pid, &w.status, WNOHANG, &w.usage);
      if (done == w.pid) {
        w.reaped = true;
        w.drain_until = clock::now() + std::chrono::milliseconds(200);
      }
    }
    const bool pipes_open = captures[0].fd >= 0 || captures[1].fd >= 0;
    if (w.reaped && (!pipes_open || clock::now() > *w.drain_until)) break;
    const auto now = clock::now();
    if (!w.killed && now >= deadline) {
      result.wall_timeout = true;
      w.kill_group();
      w.killed = true;
    }
    if (!pipes_open) {
      ::usleep(2000);
      continue;
    }
    pollfd fds[2];
    int count = 0;
    for (capture& c : captures) {
      if (c.fd >= 0) fds[count++] = {c.fd, POLLIN, 0};
    }
    const auto until = w.reaped ? *w.drain_until : (w.killed ? now + std::chrono::milliseconds(50) : deadline);
    const long wait_ms =
        std::clamp<long>(long(std::chrono::duration_cast<std::chrono::milliseconds>(until - now).count()), 1, 50);
    const int ready = ::poll(fds, nfds_t(count), int(wait_ms));
    if (ready < 0 && errno != EINTR) break;
    read_ready(fds, count, captures, limits.capture_bytes);
    if (!w.killed && result.out_bytes + result.err_bytes > limits.output_kill_bytes) {
      result.output_flood = true;
      w.kill_group();
      w.killed = true;
    }
  }
}

// The time, resources and end of the reaped child.
void record_end(const watched_child& w, clock::time_point start, process_result& result) {
  result.wall_s = std::chrono::duration<double>(clock::now() - start).count();
  result.cpu_s = double(w.usage.ru_utime.tv_sec + w.usage.ru_stime.tv_sec) +
                 double(w.usage.ru_utime.tv_usec + w.usage.ru_stime.tv_usec) * 1e-6;
  result.max_rss_kb = w.usage.ru_maxrss;
  if (WIFEXITED(w.status)) {
    result.exited = true;
    result.exit_code = WEXITSTATUS(w.status);
  } else if (WIFSIGNALED(w.status)) {
    result.signal = WTERMSIG(w.status);
  }
}

}  // namespace

int processes_of_current_user() {
  int count = 0;
  const uid_t me = ::getuid();
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", error)) {
    struct stat st;
    if (::stat(entry.path().c_str(), &st) == 0 && st.st_uid == me &&
        entry.path().filename().string().find_first_not_of("0123456789") == std::string::npos) {
      ++count;
    }
  }
  return count;
}

process_result run_process(const process_spec& spec) {
  process_result result;
  if (spec.argv.empty()) {
    result.start_error = "no command";
    return result;
  }
  std::vector<char*> argv = null_terminated(spec.argv), envp = null_terminated(spec.env);
  std::vector<sock_filter> filter, state_filter;
  if (spec.sockets != process_spec::network::allowed) {
    filter = socket_filter(spec.sockets == process_spec::network::unix_and_netlink);
  }
  if (spec.no_shared_state) state_filter = shared_state_filter();
  pipes p;
  if (!open_pipes(p, result.start_error)) return result;

  // A copy above 9, so that the child's dup2 onto 0 to 3 cannot overwrite it first.
  const int pass_fd = spec.pass_fd >= 0 ? ::fcntl(spec.pass_fd, F_DUPFD_CLOEXEC, 10) : -1;
  const auto start = clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) child(spec, argv.data(), envp.data(), p.out[1], p.err[1], p.status[1], pass_fd, filter, state_filter);
  for (int fd : {p.out[1], p.err[1], p.status[1]}) ::close(fd);
  if (pass_fd >= 0) ::close(pass_fd);
  if (pid < 0) {
    result.start_error = std::string("fork: ") + std::strerror(errno);
    for (int fd : {p.out[0], p.err[0], p.status[0]}) ::close(fd);
    return result;
  }
  ::setpgid(pid, pid);  // also from here, so that a kill cannot come before the child's own call

  watched_child w;
  w.pid = pid;
  result.start_error = start_failure(p.status[0]);
  if (!result.start_error.empty()) {
    for (int fd : {p.out[0], p.err[0]}) ::close(fd);
    ::waitpid(pid, &w.status, 0);
    return result;
  }
  result.started = true;

  capture captures[2] = {{p.out[0], &result.out, &result.out_bytes}, {p.err[0], &result.err, &result.err_bytes}};
  const auto deadline = start + std::chrono::duration_cast<clock::duration>(
                                    std::chrono::duration<double>(spec.limits.wall_s > 0 ? spec.limits.wall_s : 1e9));
  follow(w, captures, deadline, spec.limits, result);
  for (capture& c : captures) {
    if (c.fd >= 0) ::close(c.fd);
  }
  if (!w.reaped) {
    w.kill_group();
    ::wait4(pid, &w.status, 0, &w.usage);
  }
  ::kill(-pid, SIGKILL);  // anything the command left running in its group
  record_end(w, start, result);
  return result;
}

}  // namespace grader
