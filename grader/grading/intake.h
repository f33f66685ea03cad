#pragma once

// A submission (a folder, a .zip, or a single source file) into a staging folder holding exactly
// the assignment's task files: each found in the submission is copied (by its name, wherever it
// sits in the tree: the shallowest copy wins), each missing one is the untouched stub, and every
// other file is listed as unknown and ignored. A folder of the kit's own grader/samples/<a>/ is
// read overlaid on its sibling correct/ (sample_overlay.h).

#include <filesystem>
#include <map>
#include <optional>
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
  bool course_layout = false;                   // the course's own files (course_layout.h), not the task files
  std::string layout_line;                      // what was recognised, when not the kit's layout
};

struct intake_limits {
  std::uintmax_t task_file_bytes = 1u << 20;  // a larger task file is refused (the stub is used)
  std::size_t listed_unknown = 200;           // unknown files listed at most
};

// A submission's files, as found: a folder (overlaid on correct/ for a kit sample), a zip
// unpacked into `scratch`, or a single file.
struct submission_file {
  std::filesystem::path relative;
  std::filesystem::file_status status;
};
struct submission_files {
  std::filesystem::path root;
  std::vector<submission_file> files;  // the shallowest first, then by name
  std::vector<std::string> notes;
};

// Throws std::invalid_argument when the submission does not exist (a usage error) and
// submission_error (zip_archive.h) when it cannot be read. `scratch` is an empty folder.
submission_files open_submission(const std::filesystem::path& submission, const manifest& kit,
                                 const assignment_info& assignment, const std::filesystem::path& scratch,
                                 const sandbox& box);

// The kit's layout: the assignment's task files into `staging` (an empty folder), as above.
staged_submission stage_task_files(const submission_files& opened, const manifest& kit,
                                   const assignment_info& assignment, const std::filesystem::path& staging,
                                   const intake_limits& limits = {});

// Both: open_submission, then stage_task_files.
staged_submission intake(const std::filesystem::path& submission, const manifest& kit,
                         const assignment_info& assignment, const std::filesystem::path& staging,
                         const std::filesystem::path& scratch, const sandbox& box, const intake_limits& limits = {});

// For another layout's staging (course_layout.h): whether a file is what an archiver or a desktop
// adds on its own (not worth listing); copying one file into `target`, or why it was refused (not
// a regular file, too large); and listing the files not `used` as unknown.
bool is_noise(const std::filesystem::path& relative);
std::optional<std::string> take_submission_file(const submission_files& opened, const submission_file& f,
                                                const std::filesystem::path& target, const intake_limits& limits);
void list_unknown_files(const submission_files& opened, const std::vector<bool>& used, const intake_limits& limits,
                        staged_submission& staged);

}  // namespace grader
