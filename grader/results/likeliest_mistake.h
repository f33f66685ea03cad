#pragma once

// The likeliest mistake of a test whose output fits several equally well. With the nearer triangle
// drawn first, "no depth test" and "depth reversed" draw the same picture; drawn last, only the
// first of them loses. A mistake that other tests of the same task name alone is the likeliest
// one: it becomes the test's mistake, and the feedback says why.

#include <vector>

#include "grading_result.h"

namespace grader {

void settle_mistakes(std::vector<test_result>& tests);

}  // namespace grader
