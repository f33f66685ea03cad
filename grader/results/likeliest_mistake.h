#pragma once

// The mistakes named, settled once every test is graded.
//
// settle_mistakes: the likeliest mistake of a test whose output fits several equally well. With the
// nearer triangle drawn first, "no depth test" and "depth reversed" draw the same picture; drawn
// last, only the first of them loses. A mistake that other tests of the same task name alone is the
// likeliest one: it becomes the test's mistake, and the feedback says why. So is it of a blank
// output (nothing drawn) that a blank model fits: a wireframe clipped away by the negated matrix.
//
// forget_mistakes_of_stubs: an untouched stub makes no mistake. A test of a task whose file is the
// stub (missing from the submission, or the same text) names none, and says the file is the stub.

#include <map>
#include <string>
#include <vector>

#include "grading_result.h"

namespace grader {

void settle_mistakes(std::vector<test_result>& tests);

// stub_files: task id -> its file, for the tasks whose file is the stub.
void forget_mistakes_of_stubs(std::vector<test_result>& tests, const std::map<std::string, std::string>& stub_files);

}  // namespace grader
