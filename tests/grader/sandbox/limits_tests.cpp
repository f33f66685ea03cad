// The limits of a whole run, not of each process (docs/instructors/grader.md, "Limits"): memory and processes
// for all of a run's processes together (its cgroup), the sizes of the sandbox's writable
// folders, and a zip's real size and its file's size. Against hostile_program.cpp, as a driver.
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "sandbox/cgroup.h"
#include "batch_test_support.h"
#include "sandbox/driver_batch.h"
#include "sandbox/sandbox.h"
#include "common/temp_dir.h"
#include "test_zip.h"
#include "grading/zip_archive.h"

namespace fs = std::filesystem;
using namespace batch_test;

namespace {

bool cgroups_work() { return grader::run_cgroup::available() != grader::cgroup_kind::none; }

batch_job job(const std::string& name, const std::vector<std::string>& args, double time_limit_s = 10) {
  return hostile_job(name, args, time_limit_s);
}

// The MiB that `hostile_program fill` says it wrote.
int written_mib(const grader::sandbox_outcome& o) {
  const size_t at = o.out.find("wrote ");
  return at == std::string::npos ? -1 : std::atoi(o.out.c_str() + at + 6);
}

}  // namespace

TEST_CASE("limits: processes that each allocate and touch memory are stopped as a whole", "[limits][no_asan]") {
  // (no_asan: the program is built without the sanitizers; their build runs the same sandbox)
  if (!cgroups_work()) {
    WARN("no writable cgroups here (" << grader::run_cgroup::unavailable_reason() << "): only rlimits");
    return;
  }
  // Six processes of 300 MiB each, every one far below the 1 GiB address space a process may
  // have, 1.8 GB together: more than the run's 1 GiB. In a batch, alone, and in rlimits mode.
  std::vector<sandbox> boxes = {sandbox(sandbox_mode::rlimits, false)};
  if (bubblewrap_works()) boxes.push_back(sandbox::instance());
  for (const sandbox& box : boxes) {
    INFO("mode " << box.mode_name());
    grader::temp_dir dir("limits-test-");
    const std::vector<driver_run> runs = grader::run_driver_batch(
        HOSTILE_PROGRAM, dir.path(),
        {job("0", {"hog", "6"}), job("1", {"output", "after.txt"}), job("2", {"hog", "2"})}, box);
    for (const driver_run& run : runs) INFO(run.outcome.describe() << "\n" << run.outcome.err);
    CHECK(runs[0].outcome.what == kind::memory_limit);
    CHECK(runs[0].outcome.describe().find("ran out of memory") != std::string::npos);
    CHECK(runs[0].outcome.describe().find("all its processes together") != std::string::npos);
    // The runs after it are whole: 600 MiB in two processes is within the limit.
    CHECK(runs[1].outcome.ok());
    CHECK(runs[2].outcome.ok());
  }
}

TEST_CASE("limits: what a run writes to /, /tmp, /dev/shm and its output folder is bounded", "[limits]") {
  if (!bubblewrap_works()) {
    WARN("bubblewrap does not work here: its folders are not tested");
    return;
  }
  grader::temp_dir dir("limits-test-");
  // fill-own first mounts a tmpfs of its own (of no stated size) where it can.
  const std::vector<driver_run> runs = grader::run_driver_batch(
      HOSTILE_PROGRAM, dir.path(),
      {job("root", {"fill-own", "/"}), job("tmp", {"fill", "/tmp"}), job("shm", {"fill-own", "/dev/shm"}),
       job("out", {"fill", "/job/out"}), job("tmp-own", {"fill-own", "/tmp"})},
      sandbox::instance());
  std::vector<int> mib;
  for (const driver_run& run : runs) {
    INFO(run.outcome.describe() << "\n" << run.outcome.out << run.outcome.err);
    CHECK(run.outcome.ok());
    mib.push_back(written_mib(run.outcome));
  }
  CHECK(mib[0] == 0);                     // read-only
  CHECK((mib[1] >= 0 && mib[1] <= 64));   // the sandbox's /tmp: 64 MiB
  CHECK(mib[2] == 0);                     // read-only
  CHECK((mib[3] >= 0 && mib[3] <= 128));  // /job, with the output folder: 128 MiB
  CHECK((mib[4] >= 0 && mib[4] <= 64));   // no tmpfs of its own
  std::uintmax_t kept = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir.path() / "out" / "out")) {
    if (entry.is_regular_file()) kept += entry.file_size();
  }
  CHECK(kept <= grader::sandbox_job_bytes);
}

TEST_CASE("limits: a zip that understates its sizes is refused while it is unpacked", "[limits][zip]") {
  grader::temp_dir dir("limits-test-");
  // Eight deflated entries of 512 KiB each (a few KB of file), which the directory says are 10
  // bytes each: 80 bytes stated, 4 MiB real, each entry below the file-size limit of 1 MiB.
  std::vector<test_zip_entry> entries;
  for (int k = 0; k < 8; ++k) {
    test_zip_entry e{"part" + std::to_string(k) + ".cpp", std::string(512 << 10, 'x')};
    e.claimed_size = 10;
    e.deflated = true;
    entries.push_back(e);
  }
  const fs::path zip = dir.path() / "forged.zip";
  write_test_zip(zip, entries);
  grader::zip_limits limits;
  limits.total_bytes = 1u << 20;
  const fs::path into = dir.path() / "unzipped";
  grader::make_folder(into);
  try {
    grader::extract_zip(zip, into, sandbox::instance(), limits);
    FAIL("a zip that unpacks to more than it states was accepted");
  } catch (const grader::submission_error& e) {
    INFO(e.what());
    CHECK(std::string(e.what()).find("unpacks to more than 1 MiB") != std::string::npos);
    CHECK(std::string(e.what()).find("its directory states 80 bytes") != std::string::npos);
  }
  CHECK(fs::is_empty(into));  // refused before a byte was written
  // Within the limit, the same zip is unpacked (unzip takes the real sizes).
  limits.total_bytes = 8u << 20;
  CHECK_NOTHROW(grader::extract_zip(zip, into, sandbox::instance(), limits));
  CHECK(fs::file_size(into / "part7.cpp") == (512u << 10));
}

TEST_CASE("limits: a huge zip file is refused before it is read", "[limits][zip][no_asan]") {
  // (no_asan: the check runs with a small address space, which the sanitizers cannot live in)
  grader::temp_dir dir("limits-test-");
  const fs::path zip = dir.path() / "huge.zip";
  {
    const int fd = ::open(zip.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    REQUIRE(fd >= 0);
    REQUIRE(::ftruncate(fd, off_t(3) << 30) == 0);  // 3 GiB, sparse: no disk used
    ::close(fd);
  }
  // In a child with 256 MiB of address space: a read of the whole file would fail there.
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    rlimit limit{256u << 20, 256u << 20};
    ::setrlimit(RLIMIT_AS, &limit);
    try {
      grader::read_zip_directory(zip);
    } catch (const grader::submission_error& e) {
      ::_exit(std::string(e.what()).find("huge.zip is larger than 32 MiB") != std::string::npos ? 0 : 2);
    } catch (...) {
      ::_exit(3);
    }
    ::_exit(4);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  INFO("status " << status << " (0: refused by its size; 3: another error, as a failed allocation)");
  CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 0));
}
