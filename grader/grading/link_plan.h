#pragma once

// One driver per variant: the set of task files a test takes from the student, linked with every
// other task file from the reference; except that a task file a test does not name comes from the
// submission when one of the variant's student files names one of its symbols and it is not
// upstream of that file (an earlier task of the assignment, or another assignment's): then the
// student's own file is linked (the stub when it does not compile). Any name counts, whatever its
// binding: a call, a weak declaration, an asm reference, a weak copy of the function (symbols.h).
// So calling the reference's rasterize_triangle_msaa from rasterize_triangle earns nothing. A
// student file whose symbol table could not be read in full is not linked at all: its variant's
// tests fail, saying why. Nor is one that calls into the engine (engine_calls.h): its variant's
// tests earn nothing, saying which names it used. The student kit links the student's files for
// every task.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "grading_context.h"
#include "student_build.h"
#include "toolchain/compile.h"

namespace grader {

struct variant {
  std::vector<std::string> files;            // named by its tests: the student's
  std::map<std::string, bool> own_siblings;  // other task files from the submission (true) or the stub (false)
  std::string note;                          // why, for the feedback
  std::string unlinkable;                    // why it was not linked (a symbol table that could not be read, a call into the engine)
  std::filesystem::path binary;
  build_step linked;
  bool compiled = true;
};

struct link_plan {
  std::vector<variant> variants;
  std::map<std::vector<std::string>, size_t> variant_of;  // by the student files a test takes
};

// The variants of the tests that run a driver, with the task files each takes from the student.
link_plan plan_variants(const grading_context& context, const student_build& build);

// Links every variant that compiled into <work>/variant-<i>/driver; what does not link goes into
// `build_log`. Returns whether every variant that could be linked was.
bool link_variants(link_plan& plan, const grading_context& context, const student_build& build,
                   const std::filesystem::path& work, int jobs, std::string& build_log);

// A variant's files as text: "a.cpp, b.cpp".
std::string files_text(const std::vector<std::string>& files, const std::string& separator = ", ");

// Why a variant's tests cannot run, for their feedback; nothing when they can.
std::optional<std::string> why_not_run(const variant& v, const student_build& build, bool in_kit);

}  // namespace grader
