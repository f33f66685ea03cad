#include "atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace grader {
namespace fs = std::filesystem;

namespace {

std::string error_text(const std::string& what, const fs::path& file) {
  return what + " " + file.string() + ": " + std::strerror(errno);
}

fs::path temporary_beside(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  return target.parent_path() /
         ("." + target.filename().string() + ".tmp." + std::to_string(getpid()) + "." + std::to_string(counter++));
}

void sync_folder(const fs::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace

void write_file_atomic(const fs::path& target, std::string_view content) {
  const fs::path temporary = temporary_beside(target);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(error_text("cannot create", temporary));
  size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string message = error_text("cannot write", temporary);
      ::close(fd);
      ::unlink(temporary.c_str());
      throw std::runtime_error(message);
    }
    done += size_t(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(temporary.c_str());
    throw std::runtime_error(error_text("cannot flush", temporary));
  }
  if (::rename(temporary.c_str(), target.c_str()) != 0) {
    const std::string message = error_text("cannot rename onto", target);
    ::unlink(temporary.c_str());
    throw std::runtime_error(message);
  }
  sync_folder(target.parent_path());
}

void copy_file_atomic(const fs::path& from, const fs::path& target) { write_file_atomic(target, read_file(from)); }

std::string read_file(const fs::path& file) {
  // Close-on-exec: another thread may be starting a sandbox meanwhile.
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(error_text("cannot read", file));
  std::string content;
  char buffer[65536];
  for (ssize_t n; (n = ::read(fd, buffer, sizeof(buffer))) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string message = error_text("cannot read", file);
      ::close(fd);
      throw std::runtime_error(message);
    }
    content.append(buffer, size_t(n));
  }
  ::close(fd);
  return content;
}

}  // namespace grader
