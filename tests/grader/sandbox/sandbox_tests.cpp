// The sandbox against a program that misbehaves on purpose (hostile_program.cpp), in both modes:
// bubblewrap (when it works here) and the rlimits fallback. Each case checks the outcome's kind
// and the sentence a student reads, that the limit held within time, and that nothing is left.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "sandbox/landlock.h"
#include "sandbox/process.h"
#include "sandbox/sandbox.h"
#include "common/temp_dir.h"

namespace fs = std::filesystem;
using grader::sandbox;
using grader::sandbox_mode;
using grader::sandbox_outcome;
using kind = grader::sandbox_outcome::kind;

namespace {

std::string unique_token() {
  std::random_device device;
  return "token" + std::to_string(::getpid()) + "x" + std::to_string(device());
}

// The modes to test: bare rlimits always, rlimits with Landlock when the kernel has it, bubblewrap
// when the probe found it working.
std::vector<sandbox> modes() {
  std::vector<sandbox> m = {sandbox(sandbox_mode::rlimits, false)};
  if (grader::landlock_ruleset::abi() > 0) m.emplace_back(sandbox_mode::rlimits, true);
  if (sandbox::instance().mode() == sandbox_mode::bubblewrap) m.emplace_back(sandbox_mode::bubblewrap);
  return m;
}

// The modes that hide files: bubblewrap, rlimits with Landlock.
std::vector<sandbox> isolating_modes() {
  std::vector<sandbox> m;
  for (const sandbox& box : modes()) {
    if (box.mode() == sandbox_mode::bubblewrap || box.landlock()) m.push_back(box);
  }
  return m;
}

// Processes whose command line holds `token` (leftovers of a run).
int processes_with(const std::string& token) {
  int count = 0;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/proc", error)) {
    // A process that ends while its cmdline is read makes the read fail (ESRCH): it is gone.
    try {
      std::ifstream in(entry.path() / "cmdline", std::ios::binary);
      std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (cmdline.find(token) != std::string::npos) ++count;
    } catch (const std::ios_base::failure&) {
    }
  }
  return count;
}

struct run_setup {
  grader::temp_dir dir{"sandbox-test-"};
  fs::path out = dir.path() / "out";
  run_setup() { grader::make_folder(out); }
};

sandbox_outcome run_hostile(const sandbox& box, const run_setup& setup, std::vector<std::string> args,
                            grader::process_limits limits = {}) {
  const grader::sandbox_mount program{HOSTILE_PROGRAM, "/job/hostile_program", false};
  const grader::sandbox_mount out{setup.out, "/job/out", true};
  grader::sandbox_request request;
  request.argv = {box.visible(program)};
  request.argv.insert(request.argv.end(), args.begin(), args.end());
  request.mounts = {program, out};
  request.cwd = out.inside;
  if (limits.wall_s == 0) limits.wall_s = 10;
  if (limits.cpu_s == 0) limits.cpu_s = 5;
  if (limits.address_space == 0) limits.address_space = 1ull << 30;
  if (limits.file_size == 0) limits.file_size = 16ull << 20;
  if (limits.processes == 0) limits.processes = 16;
  request.limits = limits;
  return box.run(request);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("sandbox: a program that loops forever is stopped by the CPU or wall-clock limit", "[sandbox]") {
  for (const sandbox& box : modes()) {
    INFO("mode " << box.mode_name());
    run_setup setup;
    grader::process_limits limits;
    limits.cpu_s = 1;
    limits.wall_s = 3;
    const std::string token = unique_token();
    const sandbox_outcome o = run_hostile(box, setup, {"loop", token}, limits);
    INFO(o.describe());
    CHECK((o.what == kind::cpu_limit || o.what == kind::timed_out));
    CHECK(contains(o.describe(), "endless loop"));
    CHECK(o.wall_s < 3.5);
    CHECK(processes_with(token) == 0);
  }
}

TEST_CASE("sandbox: a crash is reported with the signal's name", "[sandbox]") {
  for (const sandbox& box : modes()) {
    INFO("mode " << box.mode_name());
    run_setup setup;
    const sandbox_outcome segv = run_hostile(box, setup, {"crash"});
    CHECK(segv.what == kind::crashed);
    CHECK(contains(segv.describe(), "SIGSEGV"));
    const sandbox_outcome abrt = run_hostile(box, setup, {"abort"});
    CHECK(abrt.what == kind::crashed);
    CHECK(contains(abrt.describe(), "SIGABRT"));
  }
}

TEST_CASE("sandbox: allocating without bound hits the memory limit", "[sandbox]") {
  for (const sandbox& box : modes()) {
    INFO("mode " << box.mode_name());
    run_setup setup;
    grader::process_limits limits;
    limits.address_space = 512ull << 20;
    const sandbox_outcome o = run_hostile(box, setup, {"allocate"}, limits);
    INFO(o.describe() << "\n" << o.err);
    CHECK(o.what == kind::memory_limit);
    CHECK(contains(o.describe(), "ran out of memory"));
    CHECK(contains(o.describe(), "512 MiB"));
  }
}

TEST_CASE("sandbox: a fork bomb is contained and leaves no process behind", "[sandbox]") {
  for (const sandbox& box : modes()) {
    INFO("mode " << box.mode_name());
    run_setup setup;
    grader::process_limits limits;
    limits.cpu_s = 2;
    limits.wall_s = 3;
    limits.processes = 16;
    const std::string token = unique_token();
    const auto start = std::chrono::steady_clock::now();
    const sandbox_outcome o = run_hostile(box, setup, {"fork", token}, limits);
    INFO(o.describe());
    CHECK(!o.ok());
    CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 5);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    CHECK(processes_with(token) == 0);
  }
}

TEST_CASE("sandbox: a huge file stops at the file-size limit", "[sandbox]") {
  for (const sandbox& box : modes()) {
    INFO("mode " << box.mode_name());
    run_setup setup;
    const sandbox_outcome o = run_hostile(box, setup, {"huge-file"});
    CHECK(o.what == kind::output_limit);
    CHECK(contains(o.describe(), "file larger than 16 MiB"));
    CHECK(fs::file_size(setup.out / "huge.bin") <= (16u << 20));
  }
}

TEST_CASE("sandbox: flooding stdout is cut at the capture cap and stopped", "[sandbox]") {
  for (const sandbox& box : modes()) {
    INFO("mode " << box.mode_name());
    run_setup setup;
    grader::process_limits limits;
    limits.capture_bytes = 4096;
    limits.output_kill_bytes = 4u << 20;
    const sandbox_outcome o = run_hostile(box, setup, {"flood"}, limits);
    CHECK(o.what == kind::output_limit);
    CHECK(contains(o.describe(), "printed more than 4 MiB"));
    CHECK(o.out.size() == 4096);
    CHECK(o.out_truncated);
  }
}

TEST_CASE("sandbox: a non-zero exit status is reported as such", "[sandbox]") {
  for (const sandbox& box : modes()) {
    INFO("mode " << box.mode_name());
    run_setup setup;
    const sandbox_outcome o = run_hostile(box, setup, {"exit", "3"});
    CHECK(o.what == kind::exit_status);
    CHECK(contains(o.describe(), "exited with status 3"));
    const sandbox_outcome ok = run_hostile(box, setup, {"output", "out.txt"});
    CHECK(ok.ok());
    CHECK(fs::exists(setup.out / "out.txt"));
  }
}

TEST_CASE("sandbox: the repository, the hidden tests and other folders are out of reach", "[sandbox]") {
  if (isolating_modes().empty()) {
    WARN("neither bubblewrap nor Landlock works here: the bare rlimits mode does not hide files");
    return;
  }
  const std::vector<fs::path> secrets = {fs::path(KIT_ROOT) / "reference" / "a2" / "inside_triangle.cpp",
                                         fs::path(KIT_ROOT) / "grader" / "tests",
                                         fs::path(KIT_ROOT) / "framework" / "kit.cmake"};
  for (const fs::path& secret : secrets) {
    INFO(secret.string());
    // Outside the sandbox the program does read it (so the check below can fail) ...
    grader::process_spec direct;
    direct.argv = {HOSTILE_PROGRAM, "read", secret.string()};
    const grader::process_result outside = grader::run_process(direct);
    REQUIRE(outside.exited);
    CHECK(outside.exit_code == 1);
    // ... inside, the open fails.
    for (const sandbox& box : isolating_modes()) {
      INFO("mode " << box.mode_name());
      run_setup setup;
      const sandbox_outcome inside = run_hostile(box, setup, {"read", secret.string()});
      CHECK(inside.what == kind::ok);
    }
  }
}

TEST_CASE("sandbox: no network connection can be made", "[sandbox]") {
  // A listener on the loopback, reachable from outside the sandbox.
  const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
  REQUIRE(listener >= 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  REQUIRE(::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0);
  REQUIRE(::listen(listener, 8) == 0);
  socklen_t length = sizeof(address);
  ::getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length);
  const std::string port = std::to_string(ntohs(address.sin_port));

  grader::process_spec direct;
  direct.argv = {HOSTILE_PROGRAM, "connect", port};
  const grader::process_result outside = grader::run_process(direct);
  CHECK(outside.exit_code == 1);  // it does connect when not sandboxed
  for (const sandbox& box : modes()) {
    INFO("mode " << box.mode_name());
    run_setup setup;
    const sandbox_outcome inside = run_hostile(box, setup, {"connect", port});
    CHECK(inside.what == kind::ok);  // status 0: no connection
  }
  ::close(listener);
}

TEST_CASE("sandbox: a program cannot write outside its output folder", "[sandbox]") {
  for (const sandbox& box : modes()) {
    // As the same user without Landlock, nothing stops it.
    if (box.mode() == sandbox_mode::rlimits && !box.landlock() && ::geteuid() != 0) continue;
    INFO("mode " << box.mode_name());
    run_setup setup;
    const fs::path target = setup.dir.path() / "results.json";
    const sandbox_outcome o = run_hostile(box, setup, {"write", target.string()});
    CHECK(o.what == kind::exit_status);
    CHECK(!fs::exists(target));
  }
}

TEST_CASE("sandbox: a process left running in its own session is killed", "[sandbox]") {
  for (const sandbox& box : modes()) {
    if (box.mode() == sandbox_mode::rlimits && ::geteuid() != 0) continue;  // needs the throwaway user id
    INFO("mode " << box.mode_name());
    run_setup setup;
    const std::string token = unique_token();
    const sandbox_outcome o = run_hostile(box, setup, {"linger", "30", token});
    CHECK(o.ok());
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    CHECK(processes_with(token) == 0);
  }
}
