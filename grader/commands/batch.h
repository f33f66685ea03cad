#pragma once

// `grader batch`: every submission in a folder (a sub-folder, a .zip or a .cpp each) graded into
// <out>/<name>/, then <out>/gradebook.csv and a summary. A submission that fails to build or to
// read is a graded zero, never the end of the batch; one with results.json already is skipped
// (unless force). Killed at any moment, a restart finishes the rest: results.json is written
// last and atomically, and whatever a killed run left half-done is removed first.

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "common/manifest.h"
#include "sandbox/sandbox.h"
#include "grading/test_selection.h"

namespace grader {

struct batch_options {
  std::string assignment;
  std::filesystem::path folder, out;
  int jobs = 1;
  bool force = false;
  std::vector<std::filesystem::path> test_dirs;
  test_selection selection;  // --task, --test
};

struct batch_entry {
  std::filesystem::path path;  // the submission
  std::string name;            // its results folder under out
};

// The submissions in `folder`, sorted, with unique names: a .zip without its extension, in valid
// UTF-8 (each stray byte as "%XX"); a name the batch's own files have (gradebook.csv) or one
// already taken is the file's whole name, then with "_" appended until it is free.
std::vector<batch_entry> list_submissions(const std::filesystem::path& folder);

// Returns the exit status: 0 when every submission was graded, 3 when the grader failed on some.
int run_batch(const manifest& kit, const batch_options& options, const sandbox& box, std::ostream& out,
              std::ostream& log);

}  // namespace grader
