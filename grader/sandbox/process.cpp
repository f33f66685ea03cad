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

// In the child: only async-signal-safe calls until exec (the grader is multi-threaded).
[[noreturn]] void child(const process_spec& spec, char* const* argv, char* const* envp, int out_fd, int err_fd,
                        int status_fd, int pass_fd, const std::vector<sock_filter>& filter,
                        const std::vector<sock_filter>& state_filter) {
  ::setpgid(0, 0);
  for (int fd : spec.cgroup_fds) {  // first: all it starts is in the group (and root may still join)
    if (::write(fd, "0", 1) != 1) {
      const char message[] = "cgroup:cannot join the run's cgroup";
      [[maybe_unused]] ssize_t ignored = ::write(status_fd, message, sizeof(message) - 1);
      ::_exit(127);
    }
  }
  if (spec.oom_first) {
    const int fd = ::open("/proc/self/oom_score_adj", O_WRONLY | O_CLOEXEC);
    if (fd >= 0) {
      [[maybe_unused]] ssize_t ignored = ::write(fd, "1000", 4);
      ::close(fd);
    }
  }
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
  // Restore what a fresh process expects (the grader may block or ignore some signals).
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  for (int s : {SIGPIPE, SIGINT, SIGTERM, SIGCHLD, SIGXFSZ, SIGXCPU}) ::signal(s, SIG_DFL);

  const process_limits& l = spec.limits;
  set_limit(RLIMIT_CORE, 0, 0);
  if (l.cpu_s > 0) {
    const rlim_t seconds = rlim_t(std::ceil(l.cpu_s));
    set_limit(RLIMIT_CPU, seconds, seconds + 1);
  }
  if (l.address_space > 0) set_limit(RLIMIT_AS, l.address_space, l.address_space);
  if (l.file_size > 0) set_limit(RLIMIT_FSIZE, l.file_size, l.file_size);
  if (l.processes > 0) set_limit(RLIMIT_NPROC, rlim_t(l.processes), rlim_t(l.processes));

  int failed_errno = 0;
  const char* failed_step = "";
  if (spec.gid >= 0 && (::setgroups(0, nullptr) != 0 || ::setgid(gid_t(spec.gid)) != 0)) {
    failed_errno = errno;
    failed_step = "setgid";
  } else if (spec.uid >= 0 && ::setuid(uid_t(spec.uid)) != 0) {
    failed_errno = errno;
    failed_step = "setuid";
  } else if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0) {  // after setuid, which clears it
    failed_errno = errno;
    failed_step = "prctl";
  } else if (!spec.cwd.empty() && ::chdir(spec.cwd.c_str()) != 0) {
    failed_errno = errno;
    failed_step = "chdir";
  } else if ((spec.landlock || !filter.empty()) && ::prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0) {
    failed_errno = errno;
    failed_step = "no_new_privs";
  } else if (spec.landlock && !spec.landlock->apply()) {
    failed_errno = errno;
    failed_step = "landlock";
  } else if (!install_filter(filter) || !install_filter(state_filter)) {
    failed_errno = errno;
    failed_step = "seccomp";
  } else {
    ::execve(argv[0], argv, envp);
    failed_errno = errno;
    failed_step = "exec";
  }
  // Report the step and errno to the parent through the close-on-exec status pipe.
  char message[128];
  size_t n = 0;
  for (const char* c = failed_step; *c && n < 60; ++c) message[n++] = *c;
  message[n++] = ':';
  const char* reason = ::strerrordesc_np(failed_errno);
  for (const char* c = reason ? reason : "?"; *c && n < sizeof(message); ++c) message[n++] = *c;
  [[maybe_unused]] ssize_t ignored = ::write(status_fd, message, n);
  ::_exit(127);
}

struct capture {
  int fd = -1;
  std::string* text = nullptr;
  std::uint64_t* total = nullptr;
};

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
  std::vector<char*> argv, envp;
  for (const std::string& a : spec.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  for (const std::string& e : spec.env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  std::vector<sock_filter> filter, state_filter;
  if (spec.sockets != process_spec::network::allowed) {
    filter = socket_filter(spec.sockets == process_spec::network::unix_and_netlink);
  }
  if (spec.no_shared_state) state_filter = shared_state_filter();

  int out_pipe[2], err_pipe[2], status_pipe[2];
  if (::pipe2(out_pipe, O_CLOEXEC) != 0) {
    result.start_error = std::string("pipe: ") + std::strerror(errno);
    return result;
  }
  if (::pipe2(err_pipe, O_CLOEXEC) != 0) {
    result.start_error = std::string("pipe: ") + std::strerror(errno);
    ::close(out_pipe[0]);
    ::close(out_pipe[1]);
    return result;
  }
  if (::pipe2(status_pipe, O_CLOEXEC) != 0) {
    result.start_error = std::string("pipe: ") + std::strerror(errno);
    for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) ::close(fd);
    return result;
  }

  // A copy above 9, so that the child's dup2 onto 0 to 3 cannot overwrite it first.
  const int pass_fd = spec.pass_fd >= 0 ? ::fcntl(spec.pass_fd, F_DUPFD_CLOEXEC, 10) : -1;
  const auto start = clock::now();
  const pid_t pid = ::fork();
  if (pid == 0)
    child(spec, argv.data(), envp.data(), out_pipe[1], err_pipe[1], status_pipe[1], pass_fd, filter, state_filter);
  for (int fd : {out_pipe[1], err_pipe[1], status_pipe[1]}) ::close(fd);
  if (pass_fd >= 0) ::close(pass_fd);
  if (pid < 0) {
    result.start_error = std::string("fork: ") + std::strerror(errno);
    for (int fd : {out_pipe[0], err_pipe[0], status_pipe[0]}) ::close(fd);
    return result;
  }
  ::setpgid(pid, pid);  // also from here, so that a kill cannot come before the child's own call

  // Did exec succeed? The status pipe closes on exec (nothing read) or carries the failure.
  char status_text[160];
  ssize_t status_n;
  do {
    status_n = ::read(status_pipe[0], status_text, sizeof(status_text));
  } while (status_n < 0 && errno == EINTR);
  ::close(status_pipe[0]);
  if (status_n > 0) {
    result.start_error = std::string(status_text, size_t(status_n));
    for (int fd : {out_pipe[0], err_pipe[0]}) ::close(fd);
    int status;
    ::waitpid(pid, &status, 0);
    return result;
  }
  result.started = true;

  capture captures[2] = {{out_pipe[0], &result.out, &result.out_bytes}, {err_pipe[0], &result.err, &result.err_bytes}};
  const auto deadline = start + std::chrono::duration_cast<clock::duration>(
                                    std::chrono::duration<double>(spec.limits.wall_s > 0 ? spec.limits.wall_s : 1e9));
  bool killed = false;
  bool reaped = false;
  int status = 0;
  rusage usage{};
  std::optional<clock::time_point> drain_until;  // after the child exited: read what is left, briefly
  const auto kill_group = [&] {
    ::kill(-pid, SIGKILL);
    ::kill(pid, SIGKILL);
  };
  char buffer[65536];
  while (true) {
    if (!reaped) {
      const pid_t done = ::wait4(pid, &status, WNOHANG, &usage);
      if (done == pid) {
        reaped = true;
        drain_until = clock::now() + std::chrono::milliseconds(200);
      }
    }
    const bool open_pipes = captures[0].fd >= 0 || captures[1].fd >= 0;
    if (reaped && (!open_pipes || clock::now() > *drain_until)) break;
    const auto now = clock::now();
    if (!killed && now >= deadline) {
      result.wall_timeout = true;
      kill_group();
      killed = true;
    }
    if (!open_pipes) {
      ::usleep(2000);
      continue;
    }
    pollfd fds[2];
    int count = 0;
    for (capture& c : captures) {
      if (c.fd >= 0) fds[count++] = {c.fd, POLLIN, 0};
    }
    const auto until = reaped ? *drain_until : (killed ? now + std::chrono::milliseconds(50) : deadline);
    const long wait_ms =
        std::clamp<long>(long(std::chrono::duration_cast<std::chrono::milliseconds>(until - now).count()), 1, 50);
    const int ready = ::poll(fds, nfds_t(count), int(wait_ms));
    if (ready < 0 && errno != EINTR) break;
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
        if (c.text->size() < spec.limits.capture_bytes) {
          c.text->append(buffer, std::min(size_t(n), spec.limits.capture_bytes - c.text->size()));
        }
      }
    }
    if (!killed && result.out_bytes + result.err_bytes > spec.limits.output_kill_bytes) {
      result.output_flood = true;
      kill_group();
      killed = true;
    }
  }
  for (capture& c : captures) {
    if (c.fd >= 0) ::close(c.fd);
  }
  if (!reaped) {
    kill_group();
    ::wait4(pid, &status, 0, &usage);
  }
  ::kill(-pid, SIGKILL);  // anything the command left running in its group
  result.wall_s = std::chrono::duration<double>(clock::now() - start).count();
  result.cpu_s = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                 double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
  result.max_rss_kb = usage.ru_maxrss;
  if (WIFEXITED(status)) {
    result.exited = true;
    result.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.signal = WTERMSIG(status);
  }
  return result;
}

}  // namespace grader
