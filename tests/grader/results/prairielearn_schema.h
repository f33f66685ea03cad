#pragma once

// A check of results.json against PrairieLearn's documented external-grader results
// (docs.prairielearn.com/externalGrading/, "Grading results"): the documented fields only, each of
// its type; score in [0, 1] and present when gradable; per test 0 <= points <= max_points; images
// {label, url} with base64 PNG data URLs; the file within PrairieLearn's 1 MB.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

// Every problem found, one sentence each naming the field; empty when the file is valid.
// possible: the points the score is a fraction of (< 0: the sum of the tests' max_points); the
// score must be min(1, sum of points / possible). strict: also require every field the grader
// writes (prairielearn_results.h).
std::vector<std::string> prairielearn_schema_errors(const nlohmann::json& results, double possible = -1,
                                                    bool strict = true);
