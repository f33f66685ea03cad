#include "content_hash.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "atomic_file.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t k1 = 0x9e3779b97f4a7c15ull, k2 = 0xc2b2ae3d27d4eb4full;

std::uint64_t mix(std::uint64_t state, std::uint64_t word) {
  state ^= word * k2;
  state = (state << 31) | (state >> 33);
  return state * k1;
}

}  // namespace

// Eight bytes at a time (a reference cache check hashes about 90 MB of outputs: byte-wise FNV-1a
// took a quarter of a second of every grading), then the tail and the length, so that ("ab", "c")
// and ("a", "bc") differ.
content_hash& content_hash::add(std::string_view bytes) {
  const char* p = bytes.data();
  size_t left = bytes.size();
  for (; left >= 8; p += 8, left -= 8) {
    std::uint64_t word;
    std::memcpy(&word, p, 8);
    state_ = mix(state_, word);
  }
  std::uint64_t tail = 0;
  std::memcpy(&tail, p, left);
  state_ = mix(state_, tail);
  state_ = mix(state_, bytes.size() ^ 0xa5a5a5a5a5a5a5a5ull);
  state_ ^= state_ >> 29;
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
