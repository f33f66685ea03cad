#include "seccomp_filter.h"

#include <linux/audit.h>
#include <linux/seccomp.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/syscall.h>

#include <cerrno>
#include <cstddef>

namespace grader {

namespace {

constexpr unsigned allow = SECCOMP_RET_ALLOW;
constexpr unsigned no_such_call = SECCOMP_RET_ERRNO | (ENOSYS & SECCOMP_RET_DATA);

struct program {
  std::vector<sock_filter> p;
  void load(unsigned offset) { p.push_back(BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offset)); }
  void ret(unsigned value) { p.push_back(BPF_STMT(BPF_RET | BPF_K, value)); }
  // Loads the call's number; calls of a foreign ABI (i386's int 0x80 with socketcall, x32) are
  // refused outright. False on an unknown architecture.
  bool start() {
#if defined(__x86_64__)
    constexpr unsigned arch = AUDIT_ARCH_X86_64;
#elif defined(__aarch64__)
    constexpr unsigned arch = AUDIT_ARCH_AARCH64;
#else
    return false;
#endif
    load(offsetof(seccomp_data, arch));
    p.push_back(BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, arch, 1, 0));
    ret(no_such_call);
    load(offsetof(seccomp_data, nr));
#if defined(__x86_64__)
    p.push_back(BPF_JUMP(BPF_JMP | BPF_JGE | BPF_K, 0x40000000u, 0, 1));
    ret(no_such_call);
#endif
    return true;
  }
  void refuse_call(unsigned nr, unsigned result) {
    p.push_back(BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, nr, 0, 1));
    ret(result);
  }
};

}  // namespace

std::vector<sock_filter> socket_filter(bool allow_unix_netlink) {
  constexpr unsigned refuse = SECCOMP_RET_ERRNO | (EACCES & SECCOMP_RET_DATA);
  program f;
  if (!f.start()) return {};
  f.refuse_call(__NR_io_uring_setup, no_such_call);
  f.p.push_back(BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, __NR_socket, 1, 0));
  f.ret(allow);
  f.load(offsetof(seccomp_data, args[0]));  // the family (low 32 bits on little-endian)
  if (allow_unix_netlink) {
    f.p.push_back(BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, AF_UNIX, 2, 0));
    f.p.push_back(BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, AF_NETLINK, 1, 0));
    f.ret(refuse);
    f.ret(allow);
  } else {
    f.ret(refuse);
  }
  return f.p;
}

std::vector<sock_filter> shared_state_filter() {
  constexpr unsigned refuse = SECCOMP_RET_ERRNO | (EPERM & SECCOMP_RET_DATA);
  program f;
  if (!f.start()) return {};
  for (unsigned nr : {__NR_shmget, __NR_semget, __NR_msgget, __NR_mq_open, __NR_add_key, __NR_request_key, __NR_keyctl})
    f.refuse_call(nr, refuse);
  f.ret(allow);
  return f.p;
}

bool install_filter(const std::vector<sock_filter>& program) {
  if (program.empty()) return true;
  sock_fprog fprog{static_cast<unsigned short>(program.size()), const_cast<sock_filter*>(program.data())};
  if (::prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0) return false;
  return ::prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, &fprog) == 0;
}

}  // namespace grader
