#pragma once

// Writes small zip files for the intake tests, including ones no archiver would make (entries
// that climb out with "..", symbolic links, the encryption flag, sizes that understate the
// content): stored entries, or deflated ones (zlib).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

struct test_zip_entry {
  std::string name;
  std::string content;
  std::uint32_t unix_mode = 0100644;  // S_IFLNK | 0777 for a link (content = its target)
  bool encrypted = false;
  long long claimed_size = -1;  // >= 0: the uncompressed size the central directory states (a zip bomb's)
  bool deflated = false;        // compressed (method 8), else stored
};

void write_test_zip(const std::filesystem::path& file, const std::vector<test_zip_entry>& entries);
