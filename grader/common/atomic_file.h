#pragma once

// Result files are written atomically: the content goes to a temporary file in the same folder,
// is flushed to disk, and is renamed over the target. A reader (or a batch restarted after a
// crash) sees either the old file or the whole new one, never half of it.

#include <filesystem>
#include <string_view>

namespace grader {

void write_file_atomic(const std::filesystem::path& target, std::string_view content);

// Reads a whole file; throws std::runtime_error naming the file when it cannot.
std::string read_file(const std::filesystem::path& file);

}  // namespace grader
