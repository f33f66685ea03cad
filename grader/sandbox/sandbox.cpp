#include "sandbox.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "cgroup.h"
#include "landlock.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

constexpr int nobody = 65534;
const char* const bwrap_path = "/usr/bin/bwrap";
const char* const prlimit_path = "/usr/bin/prlimit";

std::string mib(std::uint64_t bytes) { return std::to_string(bytes / (1024 * 1024)) + " MiB"; }

std::string seconds(double s) {
  std::ostringstream out;
  out.precision(s < 10 ? 2 : 3);
  out << s << " s";
  return out.str();
}

// The system's top-level folders that are symlinks into /usr on a merged-/usr system, or real
// folders to bind read-only on an older one.
void add_system_folders(std::vector<std::string>& args) {
  args.insert(args.end(), {"--ro-bind", "/usr", "/usr"});
  for (const char* top : {"/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"}) {
    std::error_code error;
    const fs::file_status status = fs::symlink_status(top, error);
    if (error || !fs::exists(status)) continue;
    if (fs::is_symlink(status)) {
      args.insert(args.end(), {"--symlink", fs::read_symlink(top).string(), top});
    } else if (fs::is_directory(status)) {
      args.insert(args.end(), {"--ro-bind", top, top});
    }
  }
  // The dynamic loader's cache: how libraries under /usr/lib/<triplet> are found.
  args.insert(args.end(), {"--ro-bind-try", "/etc/ld.so.cache", "/etc/ld.so.cache"});
  // Debian's alternatives: some libraries under /usr are links through it (liblapack.so.3, which
  // OpenCV loads).
  args.insert(args.end(), {"--ro-bind-try", "/etc/alternatives", "/etc/alternatives"});
}

// bubblewrap 0.8's --disable-userns: no user namespace inside the sandbox, in which a command
// would be root and could mount a tmpfs of its own, of no stated size.
bool bubblewrap_disables_userns() {
  static const bool known = [] {
    process_spec spec;
    spec.argv = {bwrap_path, "--help"};
    spec.limits.wall_s = 10;
    return run_process(spec).out.find("--disable-userns") != std::string::npos;
  }();
  return known;
}

std::vector<std::string> bubblewrap_prefix(const std::vector<sandbox_mount>& mounts, const std::string& cwd,
                                           const std::vector<std::string>& env = {}) {
  std::vector<std::string> args = {bwrap_path,      "--unshare-all", "--die-with-parent",
                                   "--new-session", "--hostname",    "sandbox"};
  if (bubblewrap_disables_userns()) args.insert(args.end(), {"--unshare-user", "--disable-userns"});
  add_system_folders(args);
  args.insert(args.end(),
              {"--proc", "/proc", "--dev", "/dev", "--size", std::to_string(sandbox_tmp_bytes), "--tmpfs", "/tmp"});
  for (const sandbox_mount& m : mounts) {
    if (m.tmpfs_bytes > 0) {
      args.insert(args.end(), {"--size", std::to_string(m.tmpfs_bytes), "--tmpfs", m.inside});
    } else {
      args.insert(args.end(), {m.writable ? "--bind" : "--ro-bind", m.host.string(), m.inside});
    }
  }
  // Writable: /tmp and the writable mounts only (bubblewrap's root and /dev, with /dev/shm, are
  // tmpfs folders made read-only).
  args.insert(args.end(), {"--remount-ro", "/", "--remount-ro", "/dev"});
  args.insert(args.end(), {"--chdir", cwd.empty() ? "/tmp" : cwd, "--clearenv", "--setenv", "PATH", "/usr/bin:/bin",
                           "--setenv", "HOME", "/tmp", "--setenv", "TMPDIR", "/tmp", "--setenv", "LC_ALL", "C"});
  for (const std::string& e : env) {
    const size_t equals = e.find('=');
    if (equals != std::string::npos) args.insert(args.end(), {"--setenv", e.substr(0, equals), e.substr(equals + 1)});
  }
  args.push_back("--");
  return args;
}

bool running_as_root() { return ::geteuid() == 0; }

// A user id no account uses, one per rlimits run when the grader is root: its processes can be
// counted (RLIMIT_NPROC) and all killed afterwards.
int throwaway_uid() {
  static std::atomic<unsigned> counter{0};
  return int(2000000000u + (unsigned(::getpid()) % 100000u) * 100u + counter++ % 100u);
}

// Kills every process of `uid`: a helper that becomes that user and sends SIGKILL to all it may
// signal (kill(-1) never hits the sender itself). Twice, for processes forked in between.
void kill_all_of(int uid) {
  for (int round = 0; round < 2; ++round) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      if (::setgid(gid_t(uid)) == 0 && ::setuid(uid_t(uid)) == 0) ::kill(-1, SIGKILL);
      ::_exit(0);
    }
    if (pid > 0) {
      int status;
      ::waitpid(pid, &status, 0);
    }
  }
}

// `change` on root and everything under it, never through a link.
template <typename F>
void for_tree(const fs::path& root, F change) {
  change(root);
  std::error_code error;
  if (!fs::is_directory(fs::symlink_status(root, error))) return;
  for (auto it = fs::recursive_directory_iterator(root, error); !error && it != fs::recursive_directory_iterator();
       it.increment(error)) {
    change(it->path());
  }
}

void chown_tree(const fs::path& root, int uid) {
  for_tree(root, [uid](const fs::path& path) { ::lchown(path.c_str(), uid_t(uid), gid_t(uid)); });
}

// After a run: what was handed to the run's user goes back to the grader's own, and nothing in it
// stays writable by others (group, world) or set-id, so no later run under that user can change
// it (a reference output in the cache, a driver). Links are changed, never followed.
void hand_back(const fs::path& root) {
  for_tree(root, [](const fs::path& path) {
    struct stat st;
    if (::lstat(path.c_str(), &st) != 0) return;
    ::lchown(path.c_str(), ::geteuid(), ::getegid());
    if (!S_ISLNK(st.st_mode)) ::chmod(path.c_str(), st.st_mode & 0755);
  });
}

bool contains(const std::string& text, const char* what) { return text.find(what) != std::string::npos; }

// In a sanitizer build a crash is a report and an exit status: "AddressSanitizer: SEGV on unknown
// address 0x000000000010", or UBSan's "runtime error: ..." line. Empty when there is none.
std::string sanitizer_report(const std::string& err) {
  for (const char* marker : {"ERROR: AddressSanitizer: ", "ERROR: LeakSanitizer: ", "runtime error: "}) {
    const size_t at = err.find(marker);
    if (at == std::string::npos) continue;
    const size_t start = std::string(marker) == "runtime error: " ? at : at + 7;
    std::string line = err.substr(start, err.find('\n', start) - start);
    const size_t pc = line.find(" (pc ");
    return pc == std::string::npos ? line : line.substr(0, pc);
  }
  return "";
}

// $GRADER_SANDBOX=rlimits-no-landlock: the bare rlimits mode (to test it, or on a kernel whose
// Landlock misbehaves).
bool landlock_disabled() {
  const char* forced = std::getenv("GRADER_SANDBOX");
  return forced && std::string(forced) == "rlimits-no-landlock";
}

std::string& probe_note() {
  static std::string note;
  return note;
}

sandbox_mode probe() {
  if (const char* forced = std::getenv("GRADER_SANDBOX")) {
    if (std::string(forced) == "rlimits" || std::string(forced) == "rlimits-no-landlock") {
      probe_note() = "the rlimits mode was asked for ($GRADER_SANDBOX=" + std::string(forced) + ")";
      return sandbox_mode::rlimits;
    }
  }
  if (::access(bwrap_path, X_OK) != 0) {
    probe_note() = std::string(bwrap_path) + " is not installed (Debian package bubblewrap)";
    return sandbox_mode::rlimits;
  }
  process_spec spec;
  spec.argv = bubblewrap_prefix({}, "");
  spec.argv.push_back("/usr/bin/true");
  spec.limits.wall_s = 20;
  if (running_as_root()) spec.uid = spec.gid = nobody;
  const process_result result = run_process(spec);
  if (result.exited && result.exit_code == 0) return sandbox_mode::bubblewrap;
  const std::string why = result.err.substr(0, result.err.find('\n'));
  probe_note() = "bubblewrap does not work here (" + (why.empty() ? result.start_error : why) +
                 "); it needs unprivileged user namespaces, which some containers forbid";
  return sandbox_mode::rlimits;
}

// One group for all the run's processes: their memory and number together (cgroup.h), where
// there are cgroups and such limits.
bool wants_group(const process_limits& l) {
  return run_cgroup::available() != cgroup_kind::none && (l.memory > 0 || l.processes > 0);
}

std::unique_ptr<run_cgroup> make_group(const process_limits& l) {
  // Beside the command's processes: bubblewrap's two, and a batch's runner.
  return std::make_unique<run_cgroup>(cgroup_limits{l.memory, l.processes > 0 ? l.processes + 4 : 0});
}

// The folder the command gets as its fd 3.
int open_fd_folder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open " + folder.string());
  return fd;
}

// bubblewrap's command line before the command's, the process limit counted inside its user
// namespace, and local sockets only. Returns the user to run as (-1: the grader's own).
int prepare_bubblewrap(process_spec& spec, const sandbox_request& request, const std::vector<sandbox_mount>& mounts) {
  spec.argv = bubblewrap_prefix(mounts, request.cwd, request.env);
  if (request.limits.processes > 0 && ::access(prlimit_path, X_OK) == 0) {
    // Inside bubblewrap's user namespace the count is of that namespace's processes only.
    const std::string n = std::to_string(request.limits.processes);
    spec.argv.insert(spec.argv.end(), {prlimit_path, "--nproc=" + n + ":" + n, "--"});
    spec.limits.processes = 0;
  }
  spec.sockets = process_spec::network::unix_and_netlink;
  return running_as_root() ? nobody : -1;
}

// What the command may reach: the system's programs and libraries, its own folders, and the few
// files of /dev and /etc that programs open.
std::unique_ptr<landlock_ruleset> landlock_rules_for(const sandbox_request& request, const fs::path& private_tmp) {
  std::vector<landlock_rule> rules = {{"/usr"},         {"/etc/ld.so.cache"}, {"/etc/alternatives"},
                                      {"/proc"},        {"/dev/null", true},  {"/dev/zero"},
                                      {"/dev/urandom"}, {"/dev/random"},      {private_tmp.string(), true}};
  for (const char* top : {"/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"}) {
    std::error_code error;
    if (fs::is_directory(fs::symlink_status(top, error))) rules.push_back({top});  // not a link into /usr
  }
  for (const sandbox_mount& m : request.mounts) rules.push_back({m.host.string(), m.writable});
  return std::make_unique<landlock_ruleset>(rules);
}

// The rlimits mode: a private temporary folder (made here, into private_tmp) as home and working
// folder, an environment of its own and no sockets. Returns the user to run as (-1: the
// grader's own).
int prepare_rlimits(process_spec& spec, const sandbox_request& request, fs::path& private_tmp) {
  char pattern[] = "/tmp/grader-sandbox-XXXXXX";
  if (!::mkdtemp(pattern)) throw std::runtime_error("cannot create a private temporary folder in /tmp");
  private_tmp = pattern;
  spec.sockets = process_spec::network::none;
  int run_uid = -1;
  if (running_as_root()) {
    run_uid = throwaway_uid();
    chown_tree(private_tmp, run_uid);
  } else if (spec.limits.processes > 0) {
    spec.limits.processes += processes_of_current_user();  // the limit counts every process of the user
  }
  spec.env = {"PATH=/usr/bin:/bin", "HOME=" + private_tmp.string(), "TMPDIR=" + private_tmp.string(), "LC_ALL=C"};
  spec.env.insert(spec.env.end(), request.env.begin(), request.env.end());
  spec.cwd = private_tmp.string();
  for (const sandbox_mount& m : request.mounts) {
    if (!request.cwd.empty() && m.inside == request.cwd) spec.cwd = m.host.string();
  }
  return run_uid;
}

// The run's user gets its writable folders (before the run) and gives them back (after).
void hand_over(const sandbox_request& request, int run_uid) {
  for (const sandbox_mount& m : request.mounts) {
    if (m.writable && m.tmpfs_bytes == 0) chown_tree(m.host, run_uid);
  }
  if (!request.fd_folder.empty()) chown_tree(request.fd_folder, run_uid);
}

void take_back(const sandbox_request& request) {
  for (const sandbox_mount& m : request.mounts) {
    if (m.writable) hand_back(m.host);
  }
  if (!request.fd_folder.empty()) hand_back(request.fd_folder);
}

}  // namespace

std::string sandbox_outcome::sentence() const {
  const std::string text = describe();
  return !text.empty() && (text.back() == '?' || text.back() == '.') ? text : text + ".";
}

std::string sandbox_outcome::describe() const {
  switch (what) {
    case kind::ok:
      return "ran normally";
    case kind::exit_status:
      return "exited with status " + std::to_string(exit_code) + " (an error it reported itself; see its stderr)";
    case kind::crashed: {
      if (signal == 0) return "crashed: " + detail;
      std::string text = "crashed: " + signal_name(signal);
      if (signal == SIGSEGV || signal == SIGBUS) text += ", an access outside an array or through a bad pointer?";
      if (signal == SIGABRT) text += ", a failed assertion or an uncaught exception?";
      if (signal == SIGFPE) text += ", an integer division by zero?";
      return text;
    }
    case kind::timed_out:
      return "ran out of time: stopped after " + seconds(wall_s) + " (" + detail + "); an endless loop?";
    case kind::cpu_limit:
      return "used more CPU time than allowed (" + detail + "); an endless loop?";
    case kind::memory_limit:
      return "ran out of memory (" + detail + "); memory allocated without bound?";
    case kind::output_limit:
      return "hit an output limit: " + detail;
    case kind::not_started:
      return "could not be started: " + detail;
  }
  return "?";
}

const sandbox& sandbox::instance() {
  static const sandbox probed(probe(), !landlock_disabled());
  return probed;
}

sandbox::sandbox(sandbox_mode mode, bool use_landlock)
    : mode_(mode), landlock_(mode == sandbox_mode::rlimits && use_landlock && landlock_ruleset::abi() > 0) {}

std::string sandbox::mode_name() const {
  if (mode_ == sandbox_mode::bubblewrap) return "bubblewrap";
  return landlock_ ? "rlimits+landlock" : "rlimits";
}

std::string sandbox::limits_name() { return run_cgroup::kind_name(); }

std::string sandbox::fallback_reason() {
  instance();
  return probe_note();
}

std::string sandbox::visible(const sandbox_mount& mount) const {
  return mode_ == sandbox_mode::bubblewrap ? mount.inside : mount.host.string();
}

sandbox_outcome sandbox::run(const sandbox_request& request) const {
  process_spec spec;
  spec.limits = request.limits;
  std::unique_ptr<run_cgroup> group;
  std::vector<sandbox_mount> mounts = request.mounts;
  if (wants_group(request.limits)) {
    try {
      group = make_group(request.limits);
    } catch (const std::exception& e) {
      sandbox_outcome o;  // not_started: a grader error, never the student's
      o.detail = e.what();
      return o;
    }
    spec.cgroup_fds = group->join_fds();
    if (!request.memory_events_inside.empty()) mounts.push_back({group->memory_events(), request.memory_events_inside});
  }
  int fd_folder = -1;
  if (!request.fd_folder.empty()) spec.pass_fd = fd_folder = open_fd_folder(request.fd_folder);
  int run_uid = -1;
  fs::path private_tmp;
  std::unique_ptr<landlock_ruleset> ruleset;
  if (mode_ == sandbox_mode::bubblewrap) {
    run_uid = prepare_bubblewrap(spec, request, mounts);
  } else {
    run_uid = prepare_rlimits(spec, request, private_tmp);
    if (landlock_) {
      ruleset = landlock_rules_for(request, private_tmp);
      spec.landlock = ruleset.get();
    }
  }
  if (run_uid >= 0) {
    spec.uid = spec.gid = run_uid;
    hand_over(request, run_uid);
  }
  spec.argv.insert(spec.argv.end(), request.argv.begin(), request.argv.end());

  process_result r = run_process(spec);
  if (group) {
    r.memory_killed = group->memory_kills() > 0;
    group.reset();  // what is left in it is killed
  }
  if (mode_ == sandbox_mode::rlimits) {
    if (run_uid >= 0) kill_all_of(run_uid);
    std::error_code ignored;
    fs::remove_all(private_tmp, ignored);
  }
  if (run_uid >= 0) take_back(request);  // its processes are gone (bubblewrap's pid namespace, or kill_all_of)

  if (fd_folder >= 0) ::close(fd_folder);
  sandbox_outcome o = outcome_of(r, request.limits, mode_ == sandbox_mode::bubblewrap);
  if (mode_ == sandbox_mode::bubblewrap && r.exited && r.exit_code == 1 && r.err.rfind("bwrap:", 0) == 0) {
    o.what = sandbox_outcome::kind::not_started;  // bubblewrap's own set-up failed (status 1, "bwrap: ...")
    o.detail = r.err.substr(0, r.err.find('\n'));
  }
  return o;
}

sandbox_outcome outcome_of(const process_result& r, const process_limits& l, bool signal_in_status) {
  sandbox_outcome o;
  o.out = r.out;
  o.err = r.err;
  o.out_truncated = r.out_bytes > r.out.size();
  o.err_truncated = r.err_bytes > r.err.size();
  o.wall_s = r.wall_s;
  o.cpu_s = r.cpu_s;
  o.exit_code = r.exit_code;
  o.signal = r.signal;
  // bubblewrap reports a command killed by signal s as exit status 128 + s.
  if (signal_in_status && r.exited && r.exit_code > 128 && r.exit_code < 128 + 65) o.signal = r.exit_code - 128;
  if (!r.started) {
    o.what = sandbox_outcome::kind::not_started;
    o.detail = r.start_error;
  } else if (r.memory_killed) {
    o.what = sandbox_outcome::kind::memory_limit;
    o.detail = "the limit is " + mib(l.memory) + " of memory for all its processes together";
  } else if (r.wall_timeout) {
    o.what = sandbox_outcome::kind::timed_out;
    o.detail = "the limit is " + seconds(l.wall_s) + " of wall-clock time";
  } else if (r.output_flood) {
    o.what = sandbox_outcome::kind::output_limit;
    o.detail = "it printed more than " + mib(l.output_kill_bytes) + " and was stopped";
  } else if (o.signal == SIGXFSZ) {
    o.what = sandbox_outcome::kind::output_limit;
    o.detail = "it tried to write a file larger than " + mib(l.file_size);
  } else if (o.signal == SIGXCPU || (o.signal == SIGKILL && l.cpu_s > 0 && r.cpu_s >= std::ceil(l.cpu_s) - 0.05)) {
    o.what = sandbox_outcome::kind::cpu_limit;
    o.detail = "the limit is " + seconds(std::ceil(l.cpu_s)) + " of CPU time";
  } else if ((o.signal != 0 || r.exit_code != 0) &&
             (contains(r.err, "bad_alloc") || contains(r.err, "Cannot allocate memory") ||
              contains(r.err, "out of memory") || contains(r.err, "rss limit exhausted") ||
              (l.address_space > 0 && double(r.max_rss_kb) * 1024 > 0.8 * double(l.address_space)))) {
    o.what = sandbox_outcome::kind::memory_limit;
    o.detail = "the limit is " + mib(l.address_space) + " of address space";
  } else if (o.signal != 0) {
    o.what = sandbox_outcome::kind::crashed;
  } else if (const std::string report = sanitizer_report(r.err); r.exit_code != 0 && !report.empty()) {
    o.what = sandbox_outcome::kind::crashed;  // a sanitizer build: the report replaces the signal
    o.detail = report;
  } else if (r.exit_code != 0) {
    o.what = sandbox_outcome::kind::exit_status;
  } else {
    o.what = sandbox_outcome::kind::ok;
  }
  return o;
}

}  // namespace grader
