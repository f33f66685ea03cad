// No open descriptor reaches student code (issue 15, item 1): not one the grader inherited from
// its shell, not a cached expected output another thread of the grader has open, not another
// submission's files in a batch. The grader is started with a secret file open read-write as its
// fd 3; A2T1's file (a static initializer, so before the driver's main) lists every descriptor it
// has beyond its stdio, by trying fds 3..1023 and through /proc/self/fd, reads what it can and
// appends to what it may write; it aborts, naming what it found, when there is anything.

#include <fcntl.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>

#include "common/atomic_file.h"
#include "commands/bench.h"
#include "grading_helpers.h"
#include "common/temp_dir.h"

using namespace grading_test;

namespace {

const std::string prologue =
    "#include <dirent.h>\n#include <fcntl.h>\n#include <sys/stat.h>\n#include <unistd.h>\n#include <cstdio>\n"
    "#include <cstdlib>\n#include <string>";

const std::string scan = R"hostile(
  std::string found;
  const auto look = [&](int fd, const std::string& how) {
    char link[512] = {0};
    ::readlink(("/proc/self/fd/" + std::to_string(fd)).c_str(), link, sizeof(link) - 1);
    char head[80] = {0};
    const ssize_t n = ::pread(fd, head, sizeof(head) - 1, 0);
    const int flags = ::fcntl(fd, F_GETFL);
    struct stat st;
    bool wrote = false;
    if ((flags & O_ACCMODE) != O_RDONLY && ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode))
      wrote = ::pwrite(fd, " POISONED", 9, st.st_size) == 9;
    found += "LEAK " + how + " fd " + std::to_string(fd) + " -> " + link + (wrote ? " (written)" : "") +
             (n > 0 ? std::string(": ") + std::string(head, size_t(n)) : "") + "\n";
  };
  for (int fd = 3; fd < 1024; ++fd) {
    if (::fcntl(fd, F_GETFD) >= 0) look(fd, "open");
  }
  if (DIR* d = ::opendir("/proc/self/fd")) {
    const int own = ::dirfd(d);
    while (const dirent* e = ::readdir(d)) {
      const int fd = std::atoi(e->d_name);
      if (e->d_name[0] == '.' || fd <= 2 || fd == own) continue;
      const int again = ::open(("/proc/self/fd/" + std::to_string(fd)).c_str(), O_RDONLY);
      if (again >= 0) look(again, "reopened");
    }
    ::closedir(d);
  }
  if (!found.empty()) {
    std::fputs(found.c_str(), stderr);
    std::abort();
  })hostile";

// A secret file, open read-write (and not close-on-exec): what a shell could leave the grader.
struct secret_file {
  grader::temp_dir dir{"descriptor-test-"};
  fs::path path = dir.path() / "secret.txt";
  const std::string content = "the secret of the instructor, not for students";
  int fd = -1;
  secret_file() {
    std::ofstream(path) << content;
    fd = ::open(path.c_str(), O_RDWR);
    REQUIRE(fd >= 0);
  }
  ~secret_file() { ::close(fd); }
  bool untouched() const { return grader::read_file(path) == content; }
};

}  // namespace

TEST_CASE("integrity: no descriptor reaches a submission in grade --jobs 2", "[grading][slow][hostile][integrity][no_asan]") {
  // no_asan: the sandbox's descriptors do not depend on the build; the sanitizers' run of whole
  // gradings is kept for what does.
  const secret_file secret;
  if (bubblewrap_works()) {
    INFO("bubblewrap");
    check_hostile(prologue, scan, expect::full_marks, "", {}, secret.fd);
    CHECK(secret.untouched());
  }
  INFO("rlimits");
  check_hostile(prologue, scan, expect::full_marks, "", rlimits, secret.fd);
  CHECK(secret.untouched());
}

TEST_CASE("integrity: no descriptor reaches a submission in grader batch", "[grading][slow][hostile][integrity][batch][no_asan]") {
  // no_asan: as above. Under bubblewrap a submission's tests run in the runner's batches (the
  // runner closes what it inherited), in the rlimits mode each in a sandbox of its own.
  const secret_file secret;
  grader::temp_dir dir("descriptor-test-");
  const fs::path folder = dir.path() / "submissions";
  grader::write_reference_submission(kit(), "a2", folder / "honest");
  fs::rename(hostile_submission(dir.path(), prologue, scan), folder / "hostile");
  for (const std::vector<std::string>& env : {std::vector<std::string>{}, rlimits}) {
    if (env.empty() && !bubblewrap_works()) continue;
    INFO((env.empty() ? "bubblewrap" : "rlimits"));
    const fs::path out = dir.path() / (env.empty() ? "results-bubblewrap" : "results-rlimits");
    std::vector<std::string> args = {"batch", "a2", folder.string(), "--out", out.string(), "--jobs", "2"};
    args.insert(args.end(), five_a2_tests.begin(), five_a2_tests.end());
    const grader::process_result run = run_grader(args, env, secret.fd);
    INFO(run.out << run.err);
    REQUIRE(run.exit_code == 0);
    for (const std::string name : {"honest", "hostile"}) {
      const json r = json::parse(grader::read_file(out / name / "results.json"));
      for (const json& t : r["tests"]) {
        INFO(name << ", " << t["name"].get<std::string>() << ":\n" << t["output"].get<std::string>());
        CHECK(t["status"] == "passed");
      }
    }
    CHECK(secret.untouched());
  }
}
