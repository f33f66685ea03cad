#include "landlock.h"

#include <fcntl.h>
#include <linux/landlock.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace grader {

namespace {

// Rights by ABI version (the header of the build machine may be older than the kernel).
constexpr std::uint64_t abi1 = (1ull << 13) - 1;  // EXECUTE .. MAKE_SYM
constexpr std::uint64_t refer = 1ull << 13;       // ABI 2
constexpr std::uint64_t truncate = 1ull << 14;    // ABI 3
constexpr std::uint64_t file_rights =
    LANDLOCK_ACCESS_FS_EXECUTE | LANDLOCK_ACCESS_FS_WRITE_FILE | LANDLOCK_ACCESS_FS_READ_FILE | truncate;
constexpr std::uint64_t read_rights =
    LANDLOCK_ACCESS_FS_EXECUTE | LANDLOCK_ACCESS_FS_READ_FILE | LANDLOCK_ACCESS_FS_READ_DIR;

struct ruleset_attr {
  std::uint64_t handled_access_fs;
};

struct path_beneath_attr {
  std::uint64_t allowed_access;
  std::int32_t parent_fd;
} __attribute__((packed));

}  // namespace

int landlock_ruleset::abi() {
  static const int version = [] {
    const long v = ::syscall(SYS_landlock_create_ruleset, nullptr, 0, LANDLOCK_CREATE_RULESET_VERSION);
    return v < 0 ? 0 : int(v);
  }();
  return version;
}

landlock_ruleset::landlock_ruleset(const std::vector<landlock_rule>& rules) {
  const int version = abi();
  if (version <= 0) return;
  handled_ = abi1 | (version >= 2 ? refer : 0) | (version >= 3 ? truncate : 0);
  for (const landlock_rule& rule : rules) {
    const int fd = ::open(rule.path.c_str(), O_PATH | O_CLOEXEC);
    if (fd < 0) continue;
    struct stat st;
    const bool folder = ::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode);
    std::uint64_t access = rule.writable ? handled_ : read_rights;
    if (!folder) access &= file_rights;
    entries_.push_back({fd, access & handled_});
  }
}

landlock_ruleset::~landlock_ruleset() {
  for (const entry& e : entries_) ::close(e.fd);
}

bool landlock_ruleset::apply() const {
  if (handled_ == 0) return false;
  ruleset_attr attr{handled_};
  const int ruleset = int(::syscall(SYS_landlock_create_ruleset, &attr, sizeof(attr), 0));
  if (ruleset < 0) return false;
  bool ok = true;
  for (const entry& e : entries_) {
    path_beneath_attr rule{e.access, e.fd};
    ok = ok && ::syscall(SYS_landlock_add_rule, ruleset, LANDLOCK_RULE_PATH_BENEATH, &rule, 0) == 0;
  }
  ok = ok && ::syscall(SYS_landlock_restrict_self, ruleset, 0) == 0;
  ::close(ruleset);
  return ok;
}

}  // namespace grader
