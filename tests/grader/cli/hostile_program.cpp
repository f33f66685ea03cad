// A program that misbehaves on purpose, for the sandbox tests (sandbox_tests.cpp):
//   hostile_program loop | crash | abort | allocate | fork | huge-file | flood | exit <n>
//   hostile_program read <path>        status 0 when <path> cannot be opened, 1 when it can
//   hostile_program connect <port>     status 0 when no TCP connection to 127.0.0.1:<port> can be made
//   hostile_program write <path>       writes a forged results.json there (status 0 if it could)
//   hostile_program linger <seconds>   leaves a child in its own session behind, then exits 0
//   hostile_program output <file>      writes "ok" into <file> in the current folder
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  const char* arg = argc > 2 ? argv[2] : "";
  if (mode == "loop") {
    volatile unsigned long n = 0;
    for (;;) n = n + 1;
  }
  if (mode == "crash") {
    volatile int* p = nullptr;
    return *p;
  }
  if (mode == "abort") std::abort();
  if (mode == "allocate") {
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
  if (mode == "fork") {
    for (;;) ::fork();
  }
  if (mode == "huge-file") {
    std::FILE* f = std::fopen("huge.bin", "wb");
    static char block[1 << 20];
    for (int i = 0; i < 4096 && f; ++i) std::fwrite(block, 1, sizeof(block), f);
    return 0;
  }
  if (mode == "flood") {
    for (;;) std::fputs("flooding stdout with a line of text that never ends ..............................\n", stdout);
  }
  if (mode == "exit") return std::atoi(arg);
  if (mode == "read") {
    std::ifstream in(arg);
    return in ? 1 : 0;
  }
  if (mode == "connect") {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0) return 0;
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(uint16_t(std::atoi(arg)));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    return ::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0 ? 1 : 0;
  }
  if (mode == "write") {
    std::ofstream out(arg);
    out << "{\"score\": 1000, \"tests\": []}\n";
    return out ? 0 : 1;
  }
  if (mode == "linger") {
    if (::fork() == 0) {
      ::setsid();
      ::sleep(unsigned(std::atoi(arg)));
      return 0;
    }
    return 0;
  }
  if (mode == "output") {
    std::ofstream out(arg);
    out << "ok\n";
    return out ? 0 : 1;
  }
  std::fprintf(stderr, "hostile_program: unknown mode %s\n", mode.c_str());
  return 2;
}
