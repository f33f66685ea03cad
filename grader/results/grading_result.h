#pragma once

// What grading one submission produced, before it is written as results.json and report.html.

#include <string>
#include <vector>

#include "evaluation/evaluation.h"
#include "evaluation/data/test_spec.h"

namespace grader {

enum class test_status { failed, passed };  // passed: full score

// "passed" or "failed", as every output writes it.
inline const char* to_string(test_status status) { return status == test_status::passed ? "passed" : "failed"; }

struct test_result {
  test_spec spec;
  double score = 0;  // points earned
  test_status status = test_status::failed;
  std::string output;    // the feedback a student reads (run failures say what happened)
  std::optional<std::string> mistake;
  std::vector<named_mistake> mistakes;  // what the evaluation named (likeliest_mistake.h may settle it)
  std::vector<named_mistake> blank_mistakes;  // evaluation.h
  std::vector<image_triple> images;
  double wall_s = 0, cpu_s = 0;
};

struct grading_result {
  std::string assignment;
  std::string submission;                  // as given on the command line
  std::vector<std::string> unknown_files;  // in the submission, ignored
  std::vector<std::string> missing_files;  // task files not in it: the untouched stub was used
  std::string layout_line;                 // the submission's layout, when not the kit's (course_layout.h)
  std::string build_log;                   // compiler output (trimmed)
  std::string unreadable;                  // why the submission could not be read (empty when it was)
  bool build_ok = false;
  std::string sandbox;                     // "bubblewrap" or "rlimits"
  std::string sandbox_limits;              // what bounds a test's processes together: "cgroup v2", "cgroup v1", "rlimits only"
  double execution_time = 0;               // seconds, the whole grading
  std::vector<test_result> tests;
};

}  // namespace grader
