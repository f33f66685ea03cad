#pragma once

// The student's objects of a course-layout submission (course_layout.h), as student_build.h's for
// the kit's layout: the course's source that holds a task's function (main.cpp) is compiled in
// the sandbox with the student's own headers, once; each task's function is then extracted from
// it alone (toolchain/extract_functions.h) into the object of the kit's task file it stands for,
// <objects>/<task file>/<task file>.o, so that the link plan, the engine wall and the runs are the
// kit layout's. A task whose function the source does not define, whose function reaches the
// student's own classes, or whose source does not compile, is not graded: its tests fail, saying
// why (student_build::not_gradable).

#include <filesystem>
#include <string>

#include "grading_context.h"
#include "student_build.h"

namespace grader {

student_build build_course_files(const grading_context& context, const std::filesystem::path& staging,
                                 const std::filesystem::path& work, int jobs, std::string& build_log);

}  // namespace grader
