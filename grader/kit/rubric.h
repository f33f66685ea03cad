#pragma once

// The handout's rubric section, generated from the rubric file (evaluation/data/rubric_file.h) and
// the test files, so that it can never disagree with what the grader scores.

#include <filesystem>
#include <string>
#include <vector>

#include "evaluation/data/rubric_file.h"
#include "evaluation/data/test_spec.h"

namespace grader {

// The handout's section: the rubric table (points, row, what is checked, public and hidden tests)
// and the table of public tests with their partial credit. Throws spec_error when a test's row is
// not in the rubric, or a row's tests do not add up to its points.
std::string rubric_markdown(const rubric& r, const std::vector<test_spec>& tests, const std::string& assignment);

// The handout's text with its rubric part (from the begin marker up to the end marker) replaced
// by `section`, which starts with rubric_begin_marker(). Throws spec_error when the handout has no
// markers.
std::string handout_with_rubric(const std::string& handout, const std::string& section,
                                const std::filesystem::path& handout_file);

// The first line of the generated part, naming where it comes from.
std::string rubric_begin_marker(const std::string& assignment);
inline const char* rubric_end_marker = "<!-- rubric end -->";

}  // namespace grader
