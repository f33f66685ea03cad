#pragma once

// A driver's output folder after the run, before anything trusted reads it: only regular files
// (and folders) stay, so that the grader never follows a link or opens a pipe the program left
// there, and a folder of more than 256 MiB is emptied.

#include <filesystem>
#include <string>

namespace grader {

// Cleans `out` in place; returns what was done, one line each ("" when nothing).
std::string keep_regular_files(const std::filesystem::path& out);

}  // namespace grader
