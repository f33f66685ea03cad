#pragma once

// gradebook.csv: a row per submission, a column per test (its id) and the total, read back from
// each submission's results.json, so it can be rebuilt at any time from what is on disk.

#include <filesystem>
#include <string>
#include <vector>

#include "evaluation/data/test_spec.h"

namespace grader {

struct gradebook_row {
  std::string submission;
  bool graded = false;  // results.json exists and reads
  double total = 0;
  std::vector<std::string> scores;    // per test, in the column order; empty when the test is absent
  std::vector<std::string> mistakes;  // "mistake:<id>" tags, for the instructor's eye
};

// One row per submission folder name, from <out>/<name>/results.json.
std::vector<gradebook_row> read_gradebook(const std::filesystem::path& out, const std::vector<std::string>& names,
                                          const std::vector<test_spec>& tests);

std::string gradebook_csv(const std::vector<gradebook_row>& rows, const std::vector<test_spec>& tests);

// A CSV cell: quoted when it must be; text that a spreadsheet would take for a formula (a leading
// =, +, -, @, tab or carriage return) made text by a leading ' inside the quotes.
std::string csv_field(const std::string& text);

}  // namespace grader
