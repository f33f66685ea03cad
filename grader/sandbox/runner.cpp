// build/bin/grader_runner <plan>: the tests of one batch, one after another, in the sandbox that
// bubblewrap made for the batch (driver_batch.h). Trusted code that never runs student code
// itself: each test is a fresh process (fork, its own limits, exec of the driver, so static
// initializers run per test as in a sandbox of its own), and after each test every other
// process of the sandbox is killed, its outputs are moved out of reach through fd 3, and the
// writable folders are emptied before the next one starts. On any doubt it stops; the grader
// runs the tests it did not finish one sandbox each.
#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>

#include "batch_plan.h"
#include "cgroup.h"
#include "output_folder.h"

extern char** environ;

namespace fs = std::filesystem;
using grader::batch_plan;
using grader::batch_test;

namespace {

constexpr int batch_fd = 3;  // the batch's folder (batch_plan.h)

[[noreturn]] void fail(const std::string& why) {
  std::fprintf(stderr, "grader_runner: %s\n", why.c_str());
  std::exit(3);
}

std::string read_at(const std::string& name) {
  const int fd = ::openat(batch_fd, name.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) fail("cannot read " + name + ": " + std::strerror(errno));
  std::string text;
  char buffer[65536];
  for (ssize_t n; (n = ::read(fd, buffer, sizeof(buffer))) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("cannot read " + name + ": " + std::strerror(errno));
    text.append(buffer, size_t(n));
  }
  ::close(fd);
  return text;
}

void write_fd(int fd, const std::string& text, const std::string& name) {
  for (size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("cannot write " + name + ": " + std::strerror(errno));
    done += size_t(n);
  }
  ::close(fd);
}

void write_at(const std::string& name, const std::string& text) {
  const int fd = ::openat(batch_fd, name.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) fail("cannot write " + name + ": " + std::strerror(errno));
  write_fd(fd, text, name);
}

void write_file(const std::string& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0444);
  if (fd < 0) fail("cannot write " + path + ": " + std::strerror(errno));
  write_fd(fd, text, path);
}

// Every process of the sandbox but its init (pid 1, which reaps orphans) and this one, killed,
// and gone: kill(-1) finds none left (zombies still count until reaped).
bool clear_processes() {
  for (int round = 0; round < 3000; ++round) {
    const bool none = ::kill(-1, SIGKILL) != 0 && errno == ESRCH;
    while (::waitpid(-1, nullptr, WNOHANG) > 0) {
    }
    if (none) return true;
    ::usleep(1000);
  }
  return false;
}

// Copies the (cleaned) output folder into <name>/out of the batch's folder.
void copy_out(const fs::path& out, const std::string& name) {
  if (::mkdirat(batch_fd, (name + "/out").c_str(), 0755) != 0) fail("cannot create " + name + "/out");
  for (auto it = fs::recursive_directory_iterator(out); it != fs::recursive_directory_iterator(); ++it) {
    const std::string target = name + "/out/" + fs::relative(it->path(), out).string();
    const fs::file_status status = it->symlink_status();
    if (fs::is_directory(status)) {
      if (::mkdirat(batch_fd, target.c_str(), 0755) != 0) fail("cannot create " + target);
    } else if (fs::is_regular_file(status)) {
      std::ifstream in(it->path(), std::ios::binary);
      if (!in) fail("cannot read " + it->path().string());
      write_at(target, std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
    }
  }
}

// Removes `path` and what it holds, never following a link; a mount point (EBUSY) stays.
void remove_tree(const fs::path& path) {
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0) return;
  if (S_ISDIR(st.st_mode)) {
    ::chmod(path.c_str(), 0700);  // a test may have closed it to its owner, who is this process too
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(path, error)) remove_tree(entry.path());
    if (::rmdir(path.c_str()) != 0 && errno != EBUSY) fail("cannot remove " + path.string());
  } else if (::unlink(path.c_str()) != 0 && errno != EBUSY) {
    fail("cannot remove " + path.string());
  }
}

struct scratch_folder {
  fs::path path;
  mode_t mode;
  std::set<std::string> mounts;  // what it held at the start: mount points, which no test can change
};

// Back to what it was at the start.
void empty(const scratch_folder& s) {
  if (::chmod(s.path.c_str(), s.mode) != 0) fail("cannot restore " + s.path.string());
  for (const auto& entry : fs::directory_iterator(s.path)) {
    if (!s.mounts.count(entry.path().filename().string())) remove_tree(entry.path());
  }
  for (const auto& entry : fs::directory_iterator(s.path)) {
    if (!s.mounts.count(entry.path().filename().string())) fail("cannot empty " + s.path.string());
  }
}

// The memory kills the sandbox's cgroup has counted so far (0 when there is no cgroup).
long memory_kills(const std::string& events) {
  if (events.empty()) return 0;
  std::ifstream in(events);
  return grader::oom_kills_in(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: grader_runner <plan>  (with the batch's folder as fd 3, in a sandbox)\n");
    return 2;
  }
  // kill(-1) below must reach the sandbox's processes only: bubblewrap's pid namespace, in which
  // its init is pid 1 and this program pid 2.
  if (::getpid() != 2 || ::getppid() != 1) fail("not the first program of a sandbox of its own");
  // Not dumpable: no test may read this process's memory or its fd 3 through /proc or ptrace.
  if (::prctl(PR_SET_DUMPABLE, 0, 0, 0, 0) != 0) fail("cannot make the runner undumpable");
  struct stat st;
  if (::fstat(batch_fd, &st) != 0 || !S_ISDIR(st.st_mode)) fail("fd 3 is not the batch's folder");
  if (::close_range(batch_fd, ~0u, CLOSE_RANGE_CLOEXEC) != 0) fail("cannot close fds on exec");

  try {
    const batch_plan plan = grader::plan_from(nlohmann::json::parse(read_at(argv[1])));
    std::vector<scratch_folder> scratch;
    for (const std::string& dir : plan.scratch) {
      scratch_folder s{dir, 0, {}};
      if (::stat(dir.c_str(), &st) != 0) fail("no folder " + dir);
      s.mode = st.st_mode & 07777;
      for (const auto& entry : fs::directory_iterator(dir)) s.mounts.insert(entry.path().filename().string());
      scratch.push_back(s);
    }
    std::vector<std::string> environment;
    for (char** e = environ; *e; ++e) environment.push_back(*e);

    for (const batch_test& test : plan.tests) {
      write_file(plan.input, read_at(test.name + "/input.json"));
      if (::mkdir(plan.out.c_str(), 0755) != 0) fail("cannot create " + plan.out);
      grader::process_spec spec;
      spec.argv = plan.argv;
      spec.env = environment;
      spec.env.insert(spec.env.end(), test.env.begin(), test.env.end());
      spec.cwd = plan.out;
      spec.limits = test.limits;
      // As in a sandbox of its own, where the test's program is the only process beside init.
      if (spec.limits.processes > 0) spec.limits.processes += grader::processes_of_current_user() - 1;
      spec.no_shared_state = true;
      spec.oom_first = true;  // the memory limit kills the test, not the runner
      const long kills_before = memory_kills(plan.memory_events);
      grader::process_result r = grader::run_process(spec);
      if (!clear_processes()) fail("processes of " + test.name + " outlived it");
      // One group for the batch, so the kills while this test ran are this test's.
      r.memory_killed = memory_kills(plan.memory_events) > kills_before;
      // A test may have replaced its output folder (with a link, say): then nothing of it is kept.
      if (::lstat(plan.out.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
        remove_tree(plan.out);
        if (::mkdir(plan.out.c_str(), 0755) != 0) fail("cannot create " + plan.out);
      }
      const std::string notes = grader::keep_regular_files(plan.out);
      copy_out(plan.out, test.name);
      write_at(test.name + "/stdout", r.out);
      write_at(test.name + "/stderr", r.err);
      write_at(test.name + "/outcome.json.tmp", grader::outcome_json(r, notes).dump());
      if (::renameat(batch_fd, (test.name + "/outcome.json.tmp").c_str(), batch_fd,
                     (test.name + "/outcome.json").c_str()) != 0)
        fail("cannot write " + test.name + "/outcome.json");
      for (const scratch_folder& s : scratch) empty(s);
    }
  } catch (const std::exception& e) {
    fail(e.what());
  }
  return 0;
}
