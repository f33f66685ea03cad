#include "temp_dir.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace grader {
namespace fs = std::filesystem;

namespace {
std::filesystem::path default_base() {
  const char* base = std::getenv("TMPDIR");
  return base && *base ? base : "/tmp";
}
}  // namespace

temp_dir::temp_dir(const std::string& prefix) : temp_dir(default_base(), prefix) {}

temp_dir::temp_dir(const fs::path& base, const std::string& prefix) {
  if (base != default_base()) make_folder(base);
  std::string pattern = (base / (prefix + "XXXXXX")).string();
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (!::mkdtemp(buffer.data())) throw std::runtime_error("cannot create a temporary folder " + pattern);
  path_ = buffer.data();
  ::chmod(path_.c_str(), 0755);
}

temp_dir::~temp_dir() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

std::unique_ptr<temp_dir> make_work_dir() {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(default_base(), error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("grader-work-", 0) != 0) continue;
    const pid_t pid = pid_t(std::atol(name.c_str() + 12));
    if (pid <= 0 || pid == ::getpid() || ::kill(pid, 0) == 0 || errno == EPERM) continue;
    fs::remove_all(entry.path(), error);
  }
  return std::make_unique<temp_dir>("grader-work-" + std::to_string(::getpid()) + "-");
}

void make_folder(const fs::path& folder) {
  std::error_code error;
  fs::create_directories(folder, error);
  if (error) throw std::runtime_error("cannot create the folder " + folder.string() + ": " + error.message());
  ::chmod(folder.c_str(), 0755);
}

}  // namespace grader
