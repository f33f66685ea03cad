#pragma once

// results.json in Gradescope's format (gradescope-autograders.readthedocs.io, "Autograder
// Specifications"): score, execution_time, output, visibility, stdout_visibility, and tests[] with
// name, number, score, max_score, status, output, visibility and tags. Nothing else is written.

#include <nlohmann/json.hpp>

#include "grading_result.h"
#include "common/manifest.h"

namespace grader {

nlohmann::json results_json(const grading_result& result, const assignment_info& assignment);

}  // namespace grader
