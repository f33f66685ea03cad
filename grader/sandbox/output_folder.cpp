#include "output_folder.h"

#include <vector>

namespace grader {
namespace fs = std::filesystem;

std::string keep_regular_files(const fs::path& out) {
  // Links, pipes, sockets and devices are removed without being opened.
  std::string notes;
  std::vector<fs::path> removed;
  std::error_code error;
  std::uintmax_t total = 0;
  for (auto it = fs::recursive_directory_iterator(out, error); !error && it != fs::recursive_directory_iterator();
       it.increment(error)) {
    const fs::file_status status = it->symlink_status();
    if (fs::is_directory(status)) continue;
    if (fs::is_regular_file(status)) {
      total += it->file_size();
      continue;
    }
    removed.push_back(it->path());
  }
  for (const fs::path& p : removed) {
    fs::remove(p, error);
    notes += "removed " + fs::relative(p, out).string() + " from the output folder (not a regular file)\n";
  }
  if (total > (256ull << 20)) {
    fs::remove_all(out, error);
    fs::create_directories(out, error);
    notes += "the output folder held more than 256 MiB; it was emptied\n";
  }
  return notes;
}

}  // namespace grader
