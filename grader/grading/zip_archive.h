#pragma once

// A submitted .zip: its central directory is read and checked here (no entry may leave the
// extraction folder, no symbolic links, no encryption, bounded size and count) before the
// `unzip` tool extracts it inside the sandbox.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "sandbox/sandbox.h"

namespace grader {

// Something wrong with what the student sent (not with the grader): graded as zero, with this
// message for the student.
struct submission_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct zip_entry {
  std::string name;
  std::uint64_t size = 0;  // uncompressed, as the archive states it
  bool directory = false;
  bool symlink = false;
  bool encrypted = false;
};

struct zip_limits {
  std::uint64_t total_bytes = 32ull << 20;
  std::size_t entries = 2000;
};

// Throws submission_error naming the problem: not a zip, truncated, zip64, or an entry that is
// absolute, climbs out with "..", is a symbolic link or is encrypted, or too much in all.
std::vector<zip_entry> read_zip_directory(const std::filesystem::path& zip, const zip_limits& limits = {});

// Checks, then extracts into `into` (an empty folder) with unzip in the sandbox, then checks that
// only regular files and folders came out.
void extract_zip(const std::filesystem::path& zip, const std::filesystem::path& into, const sandbox& box,
                 const zip_limits& limits = {});

}  // namespace grader
