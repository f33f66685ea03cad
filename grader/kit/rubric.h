#pragma once

// An assignment's rubric (grader/rubrics/<a>.json): the course's rows, in the handout's order,
// each with its title, its points and what its tests check. The tests carry the points; a row's
// points must be the sum of its tests' points (`rubric` field of a test file), so the handout's
// table, generated from both, can never disagree with what the grader scores.

#include <filesystem>
#include <string>
#include <vector>

#include "evaluation/data/test_spec.h"

namespace grader {

struct rubric_row {
  std::string id;      // the value of the tests' "rubric" field: "format", "A2T1", "A2T2 z-buffer", ...
  std::string title;   // what the handout shows
  std::string checks;  // what its tests check, in a few words
  double points = 0;
  bool bonus = false;
};

struct rubric {
  std::filesystem::path file;
  std::vector<rubric_row> rows;
};

// Throws spec_error naming the file and the field.
rubric load_rubric(const std::filesystem::path& file);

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
