#include "content_hash.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "atomic_file.h"

namespace grader {
namespace fs = std::filesystem;

content_hash& content_hash::add(std::string_view bytes) {
  for (unsigned char c : bytes) {
    state_ ^= c;
    state_ *= 1099511628211ull;
  }
  // A separator, so that ("ab", "c") and ("a", "bc") differ.
  const std::string size = "|" + std::to_string(bytes.size()) + "|";
  for (unsigned char c : size) {
    state_ ^= c;
    state_ *= 1099511628211ull;
  }
  return *this;
}

content_hash& content_hash::add_file(const fs::path& file) {
  try {
    return add(read_file(file));  // close-on-exec
  } catch (const std::runtime_error&) {
    return add("<missing " + file.string() + ">");
  }
}

std::vector<fs::path> regular_files_under(const fs::path& root) {
  std::vector<fs::path> files;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(root, error); !error && it != fs::recursive_directory_iterator();
       it.increment(error)) {
    if (it->is_regular_file()) files.push_back(fs::relative(it->path(), root));
  }
  std::sort(files.begin(), files.end());
  return files;
}

content_hash& content_hash::add_tree(const fs::path& root) {
  const std::vector<fs::path> files = regular_files_under(root);
  add("tree " + root.filename().string());
  for (const fs::path& file : files) {
    add(file.generic_string());
    add_file(root / file);
  }
  return *this;
}

std::string content_hash::hex() const {
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(state_));
  return text;
}

}  // namespace grader
