#pragma once

// The global symbols an object file defines and the ones it needs (readelf --syms, read as nm -P -g
// would list them, and 25 times faster to start than nm on the course's machine), so that a variant
// can tell whether a student's task file calls another task's function. Weak symbols (inline
// functions and templates from headers, defined in every object that uses them) count as neither.

#include <filesystem>
#include <set>
#include <string>

#include "sandbox.h"

namespace grader {

struct object_symbols {
  std::set<std::string> defined;    // strong global definitions
  std::set<std::string> undefined;  // references to other objects
};

// readelf runs in the sandbox: the object may be a student's. Throws std::runtime_error when it
// cannot run at all; an object it cannot read gives empty sets.
object_symbols read_symbols(const std::filesystem::path& object, const sandbox& box);

}  // namespace grader
