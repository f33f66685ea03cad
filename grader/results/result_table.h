#pragma once

// The score table printed after grading a submission: one line per test (number, points, status,
// name, the recognised mistake), the total with the sandbox mode and the time, the files missing
// or ignored, and where results.json and report.html are.

#include <filesystem>
#include <ostream>
#include <string>

#include "grading_result.h"
#include "common/manifest.h"

namespace grader {

void print_result_table(std::ostream& os, const grading_result& result, const assignment_info& assignment,
                        const std::filesystem::path& out);

}  // namespace grader
