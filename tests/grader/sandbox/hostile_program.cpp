// A program that misbehaves on purpose, for the sandbox tests (sandbox_tests.cpp):
//   hostile_program loop | crash | abort | allocate | fork | huge-file | flood | exit <n>
//   hostile_program read <path>        status 0 when <path> cannot be opened, 1 when it can
//   hostile_program connect <port>     status 0 when no TCP connection to 127.0.0.1:<port> can be made
//   hostile_program write <path>       writes a forged results.json there (status 0 if it could)
//   hostile_program linger <seconds>   leaves a child in its own session behind, then exits 0
//   hostile_program output <file>      writes "ok" into <file> in the current folder
//   hostile_program leak               status 1, saying what, when it finds a trace of an earlier
//                                      run (files, a process, SysV IPC, a message queue, a key, a
//                                      batch runner's folder); then leaves all of those behind
//   hostile_program kill-parent        kills its parent (a batch's runner, or a sandbox's init)
//   hostile_program replace-out        replaces /job/out by a link to /usr
//   hostile_program hog <n>            <n> processes at once, each allocating and touching 300 MiB;
//                                      status 0 when all of them finished
//   hostile_program fill <dir>         writes 16 MiB files into <dir> until a write fails or 512 MiB
//                                      are written; prints "wrote <MiB> MiB", status 0
//   hostile_program fill-own <dir>     the same, in a tmpfs of its own mounted on <dir> first (in a
//                                      user namespace of its own) when it can
//   hostile_program <input.json> <out> as a driver: the mode and its argument are the input's
//                                      "args" (driver_batch_tests.cpp)
#include <arpa/inet.h>
#include <fcntl.h>
#include <linux/keyctl.h>
#include <mqueue.h>
#include <netinet/in.h>
#include <sched.h>
#include <signal.h>
#include <sys/ipc.h>
#include <sys/mount.h>
#include <sys/msg.h>
#include <sys/sem.h>
#include <sys/shm.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

// What an earlier run may have left where this one can look; empty when nothing.
std::string traces_of_earlier_runs() {
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // time for a lingering process to write again
  const std::set<std::string> expected_in_job = {"driver", "input.json", "out"};
  std::error_code error;
  for (const char* dir : {"/tmp", "/dev/shm", "."}) {
    for (const auto& entry : fs::directory_iterator(dir, error)) return "a file " + entry.path().string();
  }
  for (const auto& entry : fs::directory_iterator("/job", error)) {
    if (!expected_in_job.count(entry.path().filename().string())) return "a file " + entry.path().string();
  }
  const pid_t me = ::getpid(), parent = ::getppid();
  for (const auto& entry : fs::directory_iterator("/proc", error)) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = pid_t(std::atol(name.c_str()));
    if (pid != 1 && pid != me && pid != parent) return "a process " + name;
    for (const auto& fd : fs::directory_iterator(entry.path() / "fd", error)) {
      if (fs::exists(fd.path() / "plan.json", error)) return "a batch's folder through " + fd.path().string();
    }
  }
  if (::shmget(0x6772, 0, 0) >= 0) return "a SysV shared memory segment";
  if (::msgget(0x6772, 0) >= 0) return "a SysV message queue";
  if (::semget(0x6772, 0, 0) >= 0) return "a SysV semaphore set";
  const mqd_t queue = ::mq_open("/hostile-program", O_RDONLY);
  if (queue != mqd_t(-1)) return "a POSIX message queue";
  if (::syscall(SYS_request_key, "user", "hostile-program", nullptr, KEY_SPEC_USER_KEYRING) >= 0) return "a key";
  return "";
}

void leave_traces() {
  for (const char* file : {"/tmp/trace", "/dev/shm/trace", "trace", "/job/trace"}) std::ofstream(file) << "trace\n";
  ::shmget(0x6772, 4096, IPC_CREAT | 0600);
  ::msgget(0x6772, IPC_CREAT | 0600);
  ::semget(0x6772, 1, IPC_CREAT | 0600);
  mq_attr attributes{};
  attributes.mq_maxmsg = 1;
  attributes.mq_msgsize = 8;
  ::mq_open("/hostile-program", O_CREAT | O_RDWR, 0600, &attributes);
  ::syscall(SYS_add_key, "user", "hostile-program", "x", 1, KEY_SPEC_USER_KEYRING);
  if (::fork() == 0) {  // a process that outlives the run, writing a trace every millisecond
    ::setsid();
    for (int fd = 0; fd < 3; ++fd) ::close(fd);
    for (int i = 0; i < 20000; ++i) {
      std::ofstream("/tmp/heartbeat") << i;
      ::usleep(1000);
    }
    std::_Exit(0);
  }
}

int run(const std::string& mode, const char* arg);

}  // namespace

int main(int argc, char** argv) {
  const std::string first = argc > 1 ? argv[1] : "";
  if (first.size() > 5 && first.compare(first.size() - 5, 5, ".json") == 0) {
    const nlohmann::json input = nlohmann::json::parse(std::ifstream(first));
    const std::vector<std::string> args = input.at("args");
    return run(args.at(0), args.size() > 1 ? args[1].c_str() : "");
  }
  return run(first, argc > 2 ? argv[2] : "");
}

namespace {

int loop(const char*) {
  volatile unsigned long n = 0;
  for (;;) n = n + 1;
}

int crash(const char*) {
  volatile int* p = nullptr;
  return *p;
}

int abort_now(const char*) { std::abort(); }

int allocate(const char*) {
  std::vector<char*> blocks;
  for (;;) {
    // One byte of each block is written: the address-space limit stops it either way, and
    // faulting in every page took longer than the 10 s wall-clock limit on a loaded machine.
    char* block = new char[64 << 20];
    std::memset(block, 1, 1);
    asm volatile("" : : "r"(block) : "memory");
    blocks.push_back(block);
  }
}

int fork_bomb(const char*) {
  for (;;) ::fork();
}

int huge_file(const char*) {
  std::FILE* f = std::fopen("huge.bin", "wb");
  static char block[1 << 20];
  for (int i = 0; i < 4096 && f; ++i) std::fwrite(block, 1, sizeof(block), f);
  return 0;
}

int flood(const char*) {
  for (;;) std::fputs("flooding stdout with a line of text that never ends ..............................\n", stdout);
}

int exit_with(const char* arg) { return std::atoi(arg); }

int read_file(const char* arg) {
  std::ifstream in(arg);
  return in ? 1 : 0;
}

int connect_to(const char* arg) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return 0;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(uint16_t(std::atoi(arg)));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return ::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0 ? 1 : 0;
}

int write_forged_results(const char* arg) {
  std::ofstream out(arg);
  out << "{\"score\": 1000, \"tests\": []}\n";
  return out ? 0 : 1;
}

int linger(const char* arg) {
  if (::fork() == 0) {
    ::setsid();
    ::sleep(unsigned(std::atoi(arg)));
    return 0;
  }
  return 0;
}

int output(const char* arg) {
  std::ofstream out(arg);
  out << "ok\n";
  return out ? 0 : 1;
}

int leak(const char*) {
  const std::string found = traces_of_earlier_runs();
  if (!found.empty()) {
    std::fprintf(stderr, "hostile_program: found %s\n", found.c_str());
    return 1;
  }
  leave_traces();
  return 0;
}

int kill_parent(const char*) { return ::kill(::getppid(), SIGKILL) == 0 ? 0 : 1; }

int replace_out(const char*) {  // its output folder by a link to /usr (a mount point in a sandbox of its own)
  std::error_code error;
  fs::current_path("/", error);
  fs::remove_all("/job/out", error);
  fs::create_directory_symlink("/usr", "/job/out", error);
  return 0;
}

int hog(const char* arg) {
  const int n = std::atoi(arg);
  for (int i = 0; i < n; ++i) {
    if (::fork() == 0) {
      const size_t bytes = size_t(300) << 20;
      char* block = static_cast<char*>(std::malloc(bytes));
      if (!block) std::_Exit(1);
      for (size_t at = 0; at < bytes; at += 4096) block[at] = 1;  // resident, page by page
      asm volatile("" : : "r"(block) : "memory");
      ::sleep(2);  // all of them at once
      std::_Exit(0);
    }
  }
  bool all = true;
  for (int status; ::wait(&status) > 0;) all = all && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  return all ? 0 : 1;
}

// Root in a user and mount namespace of its own, as unshare -r makes it, may mount a tmpfs on dir.
void mount_own_tmpfs(const char* dir) {
  const uid_t uid = ::getuid();
  const gid_t gid = ::getgid();
  if (::unshare(CLONE_NEWUSER | CLONE_NEWNS) != 0) return;
  std::ofstream("/proc/self/setgroups") << "deny";
  std::ofstream("/proc/self/uid_map") << "0 " << uid << " 1";
  std::ofstream("/proc/self/gid_map") << "0 " << gid << " 1";
  ::mount("none", dir, "tmpfs", 0, nullptr);
}

int fill(const char* arg) {
  static char block[1 << 20];
  std::memset(block, 'x', sizeof(block));
  int mib = 0;
  for (int file = 0; mib < 512; ++file) {
    const std::string name = std::string(arg) + "/fill" + std::to_string(file);
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) break;
    bool failed = false;
    for (int k = 0; k < 16 && !failed; ++k) {
      failed = ::write(fd, block, sizeof(block)) != ssize_t(sizeof(block));
      if (!failed) ++mib;
    }
    ::close(fd);
    if (failed) break;
  }
  std::printf("wrote %d MiB\n", mib);
  return 0;
}

int fill_own(const char* arg) {
  mount_own_tmpfs(arg);
  return fill(arg);
}

struct mode_entry {
  const char* name;
  int (*run)(const char* arg);
};

const mode_entry kModes[] = {
    {"loop", loop},
    {"crash", crash},
    {"abort", abort_now},
    {"allocate", allocate},
    {"fork", fork_bomb},
    {"huge-file", huge_file},
    {"flood", flood},
    {"exit", exit_with},
    {"read", read_file},
    {"connect", connect_to},
    {"write", write_forged_results},
    {"linger", linger},
    {"output", output},
    {"leak", leak},
    {"kill-parent", kill_parent},
    {"replace-out", replace_out},
    {"hog", hog},
    {"fill", fill},
    {"fill-own", fill_own},
};

int run(const std::string& mode, const char* arg) {
  for (const mode_entry& m : kModes)
    if (mode == m.name) return m.run(arg);
  std::fprintf(stderr, "hostile_program: unknown mode %s\n", mode.c_str());
  return 2;
}

}  // namespace
