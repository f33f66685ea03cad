#pragma once

// results.json in Gradescope's format (gradescope-autograders.readthedocs.io, "Autograder
// Specifications"): score, execution_time, output, visibility, stdout_visibility, and tests[] with
// name, number, score, max_score, status, output, visibility and tags. Nothing else is written.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "grading_result.h"
#include "common/manifest.h"

namespace grader {

// "2.3": the third test of the assignment's second task (tests are numbered by their first task).
std::vector<std::string> test_numbers(const grading_result& result, const assignment_info& assignment);

// The points a submission can reach: every test's, bonus tests' left out (they come on top).
double max_points(const std::vector<test_spec>& tests);
double max_points(const grading_result& result);
double total_score(const grading_result& result);

// The text for the whole submission: sandbox mode, files used, missing and ignored, build log.
std::string submission_summary(const grading_result& result);

nlohmann::json results_json(const grading_result& result, const assignment_info& assignment);

// The format of results.json: Gradescope's (above) or PrairieLearn's (prairielearn_results.h).
enum class results_format { gradescope, prairielearn };

// Writes <out>/results.json atomically, in the given format.
void write_results(const std::filesystem::path& out, const grading_result& result, const assignment_info& assignment,
                   results_format format = results_format::gradescope);

}  // namespace grader
