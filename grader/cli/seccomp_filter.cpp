#include "seccomp_filter.h"

#include <linux/audit.h>
#include <linux/seccomp.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/syscall.h>

#include <cerrno>
#include <cstddef>

namespace grader {

std::vector<sock_filter> socket_filter(bool allow_unix_netlink) {
#if defined(__x86_64__)
  constexpr unsigned arch = AUDIT_ARCH_X86_64;
#elif defined(__aarch64__)
  constexpr unsigned arch = AUDIT_ARCH_AARCH64;
#else
  return {};
#endif
  constexpr unsigned allow = SECCOMP_RET_ALLOW;
  constexpr unsigned refuse = SECCOMP_RET_ERRNO | (EACCES & SECCOMP_RET_DATA);
  constexpr unsigned no_such_call = SECCOMP_RET_ERRNO | (ENOSYS & SECCOMP_RET_DATA);
  std::vector<sock_filter> p;
  const auto load = [&](unsigned offset) { p.push_back(BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offset)); };
  const auto ret = [&](unsigned value) { p.push_back(BPF_STMT(BPF_RET | BPF_K, value)); };

  load(offsetof(seccomp_data, arch));
  p.push_back(BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, arch, 1, 0));
  ret(no_such_call);  // a foreign ABI (i386 int 0x80 with socketcall) is refused outright
  load(offsetof(seccomp_data, nr));
#if defined(__x86_64__)
  p.push_back(BPF_JUMP(BPF_JMP | BPF_JGE | BPF_K, 0x40000000u, 0, 1));  // x32 calls
  ret(no_such_call);
#endif
  p.push_back(BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, __NR_io_uring_setup, 0, 1));
  ret(no_such_call);
  p.push_back(BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, __NR_socket, 1, 0));
  ret(allow);
  load(offsetof(seccomp_data, args[0]));  // the family (low 32 bits on little-endian)
  if (allow_unix_netlink) {
    p.push_back(BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, AF_UNIX, 2, 0));
    p.push_back(BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, AF_NETLINK, 1, 0));
    ret(refuse);
    ret(allow);
  } else {
    ret(refuse);
  }
  return p;
}

bool install_filter(const std::vector<sock_filter>& program) {
  if (program.empty()) return true;
  sock_fprog fprog{static_cast<unsigned short>(program.size()), const_cast<sock_filter*>(program.data())};
  if (::prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0) return false;
  return ::prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, &fprog) == 0;
}

}  // namespace grader
