#pragma once

// A submission (a folder, a .zip, or a single source file) into a staging folder holding exactly
// the assignment's task files: each found in the submission is copied (by its name, wherever it
// sits in the tree: the shallowest copy wins), each missing one is the untouched stub, and every
// other file is listed as unknown and ignored. A folder of the kit's own grader/samples/<a>/ is
// read overlaid on its sibling correct/ (sample_overlay.h).

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/manifest.h"
#include "sandbox/sandbox.h"

namespace grader {

struct staged_submission {
  std::filesystem::path dir;                    // the staging folder: <task file> for every task
  std::map<std::string, bool> from_submission;  // task file -> found in the submission (else the stub)
  std::vector<std::string> unknown_files;       // relative paths, ignored
  std::vector<std::string> missing_files;       // task files the stub was used for
  std::vector<std::string> notes;               // what a student should know (duplicates, sizes)
};

struct intake_limits {
  std::uintmax_t task_file_bytes = 1u << 20;  // a larger task file is refused (the stub is used)
  std::size_t listed_unknown = 200;           // unknown files listed at most
};

// Throws std::invalid_argument when the submission does not exist (a usage error) and
// submission_error (zip_archive.h) when it cannot be read. `scratch` is an empty folder for the
// unpacked zip; `staging` an empty folder for the result.
staged_submission intake(const std::filesystem::path& submission, const manifest& kit,
                         const assignment_info& assignment, const std::filesystem::path& staging,
                         const std::filesystem::path& scratch, const sandbox& box, const intake_limits& limits = {});

}  // namespace grader
