#pragma once

// Every test that runs a driver: a sandboxed run, then the trusted comparison (evaluate()). A
// variant's runs share sandboxes (driver_batch.h): `jobs` batches of them per variant, balanced
// by cost and run at once, the longest first.

#include <filesystem>
#include <vector>

#include "grading_context.h"
#include "link_plan.h"
#include "results/grading_result.h"

namespace grader {

struct test_batch {
  size_t variant;
  std::vector<size_t> tests;  // indices into the context's tests, in order
  double cost = 0;
};

// runnable_of[v]: the tests of variant v to run.
std::vector<test_batch> plan_batches(const grading_context& context,
                                     const std::vector<std::vector<size_t>>& runnable_of, int jobs);

struct batch_times {
  std::vector<double> run_s, compare_s;  // per batch: its runs, then its comparisons
};

// Runs the batches under <work>/runs/ and scores each test into result.tests; images go into
// image_dir.
batch_times run_batches(const grading_context& context, const link_plan& plan, const std::vector<test_batch>& batches,
                        const std::filesystem::path& work, const std::filesystem::path& image_dir, int jobs,
                        grading_result& result);

}  // namespace grader
