#pragma once

// Numbers returned by calls: "matrix" (entries compared with |yours - expected| <=
// abs_tolerance + rel_tolerance * |expected|; with homogeneous_scale, any positive multiple of the
// expected matrix is accepted) and "values" (numbers, vectors, lists, the same tolerance).
// Errors: the number of entries that differ; a call that threw (or did not throw where the
// reference did) counts every entry of its expected value.

#include "evaluation/data/call_results.h"
#include "evaluation/metrics/metric.h"

namespace grader {

metric_outcome compare_numbers(const test_spec& test, const std::vector<call_result>& yours,
                               const std::vector<call_result>& expected);

}  // namespace grader
