#pragma once

// Scoring without regard to any format, which every writer of results (Gradescope's and
// PrairieLearn's results.json, report.html, the gradebook, the result table) reads: a test's
// score from its evaluation, the tests' numbers, the points possible and earned, and the text for
// the whole submission.

#include <string>
#include <vector>

#include "evaluation/evaluation.h"
#include "evaluation/data/test_spec.h"
#include "grading_result.h"
#include "common/manifest.h"

namespace grader {

// Points as files keep them: rounded to 1e-4.
double round_points(double points);

// A test's result from its evaluation: the fraction clamped to [0, 1] (0 when not finite), the
// score its share of the test's points, passed at full score; the message, mistake and images.
test_result scored_test(const test_spec& spec, const evaluation& e);

// A test that failed for a reason of its own (it could not be built or run): no points.
test_result failed_test(const test_spec& spec, const std::string& output);

// "2.3": the third test of the assignment's second task (tests are numbered by their first task).
std::vector<std::string> test_numbers(const grading_result& result, const assignment_info& assignment);

// The points a submission can reach: every test's, bonus tests' left out (they come on top).
double max_points(const std::vector<test_spec>& tests);
double max_points(const grading_result& result);
double total_score(const grading_result& result);

// The text for the whole submission: sandbox mode, files used, missing and ignored, build log.
std::string submission_summary(const grading_result& result);

}  // namespace grader
