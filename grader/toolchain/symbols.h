#pragma once

// The symbols an object file defines and the names it mentions (readelf --syms, 25 times faster
// to start than nm on the course's machine), so that a variant can tell whether a student's task
// file reaches another task's function, or the engine's (grading/engine_calls.h).

#include <filesystem>
#include <set>
#include <string>

#include "sandbox/sandbox.h"

namespace grader {

struct object_symbols {
  // Strong global definitions (not weak: inline functions and templates from headers are defined
  // weakly in every object that uses them; not an ifunc, absolute or common symbol).
  std::set<std::string> defined;
  // Weak definitions (an inline function's or a template's copy, or __attribute__((weak))).
  std::set<std::string> weak;
  // Names used and not defined here: what the link resolves against other objects and libraries.
  std::set<std::string> undefined;
  // Every name in its symbol table, whatever its binding (global, weak, local) and whether it is
  // defined or not: a call, a weak declaration, an asm reference and a weak copy all name it. A
  // versioned name ("f@V", "f@@V") is also listed without its version.
  std::set<std::string> named;
};

// readelf runs in the sandbox: the object may be a student's. Throws std::runtime_error, saying
// why, when readelf cannot run or fails, or when its listing is cut short (longer than the 8 MiB
// read, or fewer symbols than the table says it holds): a listing read in part could hide a name.
object_symbols read_symbols(const std::filesystem::path& object, const sandbox& box);

}  // namespace grader
