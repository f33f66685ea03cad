#pragma once

// A check of results.json against Gradescope's documented format (gradescope-autograders
// .readthedocs.io/en/latest/specs/, "Output format"): the known fields only, each of its type,
// visibility and status among the documented values, and the scores consistent.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

// Every problem found, one sentence each naming the field; empty when the file is valid.
// strict: also require exactly the fields the grader promises to write (docs/instructors/grader.md).
std::vector<std::string> gradescope_schema_errors(const nlohmann::json& results, bool strict = true);
