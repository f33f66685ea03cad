#include "atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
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

std::string read_file(const fs::path& file) {
  // Close-on-exec: another thread may be starting a sandbox meanwhile.
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(error_text("cannot read", file));
  // Read straight into a string of the file's size (growing it by appends copied every byte of a
  // 6 MB output several times); a file that grows meanwhile is read to its end all the same.
  struct stat info {};
  // One byte more, so that the read that finds the end needs no room of its own.
  std::string content(::fstat(fd, &info) == 0 && info.st_size > 0 ? size_t(info.st_size) + 1 : 4096, '\0');
  size_t used = 0;
  for (;;) {
    if (used == content.size()) content.resize(content.size() * 2);
    const ssize_t n = ::read(fd, content.data() + used, content.size() - used);
    if (n == 0) break;
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string message = error_text("cannot read", file);
      ::close(fd);
      throw std::runtime_error(message);
    }
    used += size_t(n);
  }
  ::close(fd);
  content.resize(used);
  return content;
}

}  // namespace grader
