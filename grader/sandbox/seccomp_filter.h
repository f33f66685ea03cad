#pragma once

// Seccomp filters. One refuses socket() for address families other than those allowed (always
// refusing io_uring, which can open sockets without socket(), and foreign system-call ABIs).
// Built before fork(); installed in the child with prctl() just before exec().

#include <linux/filter.h>

#include <vector>

namespace grader {

// allow_unix_netlink: AF_UNIX and AF_NETLINK stay allowed (bubblewrap needs netlink to set up the
// loopback of its empty network namespace). Returns an empty program on an unknown architecture.
std::vector<sock_filter> socket_filter(bool allow_unix_netlink);

// Refuses (EPERM) what would outlive a process and let a later one in the same sandbox read it:
// SysV shared memory, semaphores and message queues, POSIX message queues, keyrings. Used for
// the tests a batch runs one after another in one sandbox (runner.cpp).
std::vector<sock_filter> shared_state_filter();

// In the child after fork(): async-signal-safe. Returns false when the kernel refused.
bool install_filter(const std::vector<sock_filter>& program);

}  // namespace grader
