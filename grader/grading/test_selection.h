#pragma once

// The tests a command grades, chosen by task id (--task A2T1) and by test id (--test <id>), for
// `grader grade` and `grader selftest`.

#include <filesystem>
#include <string>
#include <vector>

#include "grade.h"
#include "common/manifest.h"
#include "evaluation/data/test_spec.h"

namespace grader {

struct test_selection {
  std::vector<std::string> tasks;     // only the tests naming one of these task ids (empty: all)
  std::vector<std::string> test_ids;  // only these tests (empty: all)
};

// The filter for prepare_grading(): the tests of the assignment (grader/tests/<a>/ and the extra
// folders) that `eligible` accepts (all when empty) and the selection names. Throws
// std::invalid_argument naming a task id that is not one of the assignment's, or a test id that is
// not among its eligible tests (`kind` says which, e.g. "public test").
test_filter selection_filter(const test_selection& selection, const manifest& kit, const std::string& assignment,
                             const std::vector<std::filesystem::path>& extra_test_dirs, const test_filter& eligible = {},
                             const std::string& kind = "test");

}  // namespace grader
