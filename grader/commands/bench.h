#pragma once

// `grader bench`: the wall time of `grader grade` on one submission (reference cache warm) and
// of `grader batch` on `count` copies of it with --jobs 1 and --jobs 2, each run as its own
// process, as an instructor would. docs/instructors/performance.md#the-grader records the figures.

#include <filesystem>
#include <ostream>
#include <string>

#include "common/manifest.h"

namespace grader {

// The reference's task files as a student would hand them in (they use the student API only).
void write_reference_submission(const manifest& kit, const std::string& assignment,
                                const std::filesystem::path& folder);

// submission empty: the reference's own task files (a full-marks submission).
int run_bench(const manifest& kit, const std::string& assignment, const std::filesystem::path& submission, int count,
              std::ostream& out);

}  // namespace grader
