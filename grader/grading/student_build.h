#pragma once

// The student's objects, compiled in the sandbox: the task files some test takes from the
// submission (all of them when a build test asks whether the whole submission builds, and in the
// student kit, which has no reference to link for the tasks a test does not name), with their
// symbol tables and the engine names each calls (engine_calls.h); in the kit, also the student's
// own files of the upstream assignments.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "toolchain/engine_calls.h"
#include "grading_context.h"
#include "toolchain/compile.h"
#include "toolchain/symbols.h"

namespace grader {

// In the student kit: a task file of an upstream assignment, the student's own
// (assignments/<owner>/, as the kit's apps link it).
struct upstream_object {
  std::string owner, file;
  build_step compiled;
  std::filesystem::path object;
};

struct student_build {
  std::filesystem::path objects;                      // <objects>/<file>/<file>.o
  std::map<std::string, build_step> compiled;         // by task file: each one some test takes
  std::map<std::string, object_symbols> symbols;      // by task file (empty when not read)
  std::map<std::string, std::string> symbols_unread;  // by task file: why its symbols could not be read
  std::map<std::string, std::vector<engine_call>> engine_uses;  // by task file: the engine names it calls, when any
  std::vector<upstream_object> upstream;              // the kit's only
  // In the kit: the task files a variant links that the student's tests do not name, when one of
  // them does not compile (every test then fails, saying so).
  std::string kit_link_failures;
  // In the course layout (course_build.h): the task files whose function cannot be graded, and why
  // (their compiled step is not ok).
  std::map<std::string, std::string> not_gradable;
  bool ok = true;  // every file compiled

  std::filesystem::path object(const std::string& file) const { return objects / file / (file + ".o"); }
};

// Compiles the files of the submission staged in `staging` into <work>/obj (and the kit's
// upstream files under <work>/upstream); what went wrong, and warnings, go into `build_log`.
student_build build_student_files(const grading_context& context, const std::filesystem::path& staging,
                                  const std::filesystem::path& work, int jobs, std::string& build_log);

}  // namespace grader
