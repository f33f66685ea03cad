#pragma once

// A private working folder, removed with everything in it when the object goes away. Created
// readable by all (0755) because the sandbox may run as another user id and must reach the
// folders bound into it.

#include <filesystem>
#include <memory>
#include <string>

namespace grader {

class temp_dir {
 public:
  // Under $TMPDIR (or /tmp), named <prefix>XXXXXX.
  explicit temp_dir(const std::string& prefix);
  // Under base (created if needed).
  temp_dir(const std::filesystem::path& base, const std::string& prefix);
  ~temp_dir();
  temp_dir(const temp_dir&) = delete;
  temp_dir& operator=(const temp_dir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The grader's working folder for this process: $TMPDIR/grader-work-<pid>-XXXXXX (the sandbox's
// user must reach it, which a results folder in a private home may not allow). Folders of
// grader processes that are gone (killed) are removed on the way.
std::unique_ptr<temp_dir> make_work_dir();

// Creates the folder (and parents) with mode 0755.
void make_folder(const std::filesystem::path& folder);

}  // namespace grader
