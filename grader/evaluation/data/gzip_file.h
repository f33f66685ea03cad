#pragma once

// Files in gzip's format (zlib): the student kit ships the reference's large expected outputs
// compressed (grader/kit/export_kit.h), the grader reads them back (outputs.h) and the kit's scan
// looks inside them (grader/kit/kit_scan.h). Inflating is bounded: a file that would inflate past
// the bound (a decompression bomb) or is not one whole gzip stream is an error naming the file.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace grader {

// The name of the compressed copy of `file`: "<file>.gz".
std::filesystem::path gzip_name(const std::filesystem::path& file);

// Writes `to`: the bytes of `from`, compressed. Throws std::runtime_error naming the file that
// cannot be read or written.
void write_gzip_copy(const std::filesystem::path& from, const std::filesystem::path& to);

struct gzip_content {
  std::optional<std::string> bytes;  // the inflated content, when it is at most the bound
  bool over_bound = false;           // the file inflates to more than the bound
  std::string error;                 // when there are no bytes: why (missing, unreadable, not gzip,
                                     // corrupt, truncated, data after the stream, over the bound),
                                     // naming the file
};

// Inflates the gzip file `file`, holding at most `max_bytes` of its content (and buffers of 64 KiB).
gzip_content read_gzip_file(const std::filesystem::path& file, std::size_t max_bytes);

}  // namespace grader
