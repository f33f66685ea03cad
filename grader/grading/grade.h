#pragma once

// Grading one submission end to end (docs/instructors/grader.md, "Data flow"), as a sequence of stages:
// intake, the sandboxed compile of the student's task files (student_build.h), one driver per
// variant (link_plan.h: the tasks a test names from the student, every other task file from the
// reference), the sandboxed runs in batches and evaluate() on the trusted side (test_runs.h). The
// reference side (grading_context.h) is prepared once and shared by every submission of a batch.

#include <filesystem>
#include <string>

#include "grading_context.h"
#include "results/grading_result.h"

namespace grader {

// Grades `submission`; images go into image_dir. Never throws for anything the submission does
// (that is a result); throws std::invalid_argument when it does not exist.
grading_result grade_submission(const grading_context& context, const std::filesystem::path& submission,
                                const std::string& label, const std::filesystem::path& image_dir,
                                const std::filesystem::path& work_base, int jobs);

}  // namespace grader
