#pragma once

// <out>/results.json in the format the grading service reads: Gradescope's
// (gradescope_results.h) or PrairieLearn's (prairielearn_results.h).

#include <filesystem>

#include "grading_result.h"
#include "common/manifest.h"

namespace grader {

enum class results_format { gradescope, prairielearn };

// Writes <out>/results.json atomically, in the given format.
void write_results(const std::filesystem::path& out, const grading_result& result, const assignment_info& assignment,
                   results_format format = results_format::gradescope);

}  // namespace grader
