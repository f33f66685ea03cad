#pragma once

// The tests a command grades, chosen by task id (--task A2T1) and by test id (--test <id>), for
// `grader grade` and `grader selftest`.

#include <string>
#include <vector>

#include "grade.h"
#include "manifest.h"
#include "test_spec.h"

namespace grader {

struct test_selection {
  std::vector<std::string> tasks;     // only the tests naming one of these task ids (empty: all)
  std::vector<std::string> test_ids;  // only these tests (empty: all)
};

// The filter for prepare_grading(): the tests `eligible` accepts that the selection names. Throws
// std::invalid_argument naming a task id that is not one of the assignment's, or a test id that is
// not among the eligible tests of `all` (`kind` says which, e.g. "public test").
test_filter selection_filter(const test_selection& selection, const assignment_info& assignment,
                             const std::vector<test_spec>& all, const test_filter& eligible, const std::string& kind);

}  // namespace grader
