#pragma once

// A content hash for cache keys (the reference's outputs, docs/instructors/grader.md): 64 bits, eight bytes
// at a time with a multiply-rotate mix, over names and contents in a fixed order. It tells versions of the instructor's own files
// apart; it is not a defence against forged collisions (nothing a student sends is hashed).

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace grader {

// The regular files under root, as paths relative to it, in sorted order.
std::vector<std::filesystem::path> regular_files_under(const std::filesystem::path& root);

class content_hash {
 public:
  content_hash& add(std::string_view bytes);
  content_hash& add_file(const std::filesystem::path& file);  // its bytes (a missing file counts as such)
  // Every regular file under root, by relative path in sorted order, names and contents.
  content_hash& add_tree(const std::filesystem::path& root);
  std::string hex() const;  // 16 hex digits

 private:
  std::uint64_t state_ = 0x243f6a8885a308d3ull;
};

}  // namespace grader
