#pragma once

// Functions taken out of a student's object, alone: for a submission in another layout than the
// kit's (grading/course_layout.h), where one file (the course's main.cpp) holds several tasks'
// functions next to the student's main() and their own classes (rst::rasterizer, Triangle), which
// bear the kit's names. The object is compiled with -ffunction-sections -fdata-sections
// (extraction_flags); `ld -r --gc-sections -u <name>...` keeps only the sections those functions
// reach (main(), the rest of the student's classes and their references are dropped); objcopy then
// removes the COMDAT groups (so that no copy of an inline function or template is shared with, or
// replaced by, the kit's), keeps only `keep` global (every other definition becomes local to the
// object) and strips the symbols no relocation needs (the names the dropped sections used, which
// `ld -r` leaves in the table). Both run in the sandbox (the object is the student's).

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "sandbox/sandbox.h"
#include "toolchain/compile.h"
#include "toolchain/symbols.h"

namespace grader {

// The compiler flags the object must be compiled with.
const std::vector<std::string>& extraction_flags();

// `object` -> `output`, defining only `keep` (each of which `object` defines) globally.
build_step extract_functions(const std::filesystem::path& object, const std::set<std::string>& keep,
                             const std::filesystem::path& output, const sandbox& box);

// The names an extracted object still leaves to the link (undefined) that are the student's own
// classes' in another layout: namespace rst's and class Triangle's (the kit defines both, so the
// link would bind them to the kit's), demangled and sorted.
std::vector<std::string> own_class_references(const object_symbols& extracted);

}  // namespace grader
