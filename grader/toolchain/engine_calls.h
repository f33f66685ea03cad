#pragma once

// The link-level wall around the student API (docs/students/README.md, "What your code may use"):
// a task file cannot include an engine header (the compile-level wall, build/student_api_wall/),
// but it could declare an engine function by hand and let the driver's link resolve it. So the
// reference cache holds the engine's names: every name in namespace rst that the engine's
// libraries define (kit_exact, kit_scene, kit_app, kit_effects: their archives, read once) or that
// the engine's headers define inline (a trusted probe of each folder's headers compiled with
// -fkeep-inline-functions), less every name the student API defines (kit_course's archive and a
// probe of framework/course/'s headers). A student's object that leaves such a name for the link
// to resolve (an undefined reference), or defines weakly a name the engine defines strongly (which
// the engine's then overrides), calls into the engine: the tests that link it earn nothing
// (link_plan.h). A name the object defines itself is its own code.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "common/manifest.h"
#include "sandbox/sandbox.h"
#include "toolchain/compile.h"
#include "toolchain/symbols.h"

namespace grader {

// Whether a mangled name is an entity of namespace rst (the engine's and the course's namespace):
// _ZN3rst..., const members _ZNK3rst..., and the special names of its entities (vtable _ZTV,
// typeinfo _ZTI and its name _ZTS, guard variables _ZGV, local entities _ZZ).
bool in_namespace_rst(const std::string& mangled);

// The name as written in C++ (the mangled name when it cannot be demangled).
std::string demangled(const std::string& mangled);

struct engine_symbols {
  std::map<std::string, std::string> folder_of;  // mangled name -> "framework/exact"
  std::set<std::string> strong;                  // those an engine archive defines strongly
};

void to_json(nlohmann::json& j, const engine_symbols& e);
void from_json(const nlohmann::json& j, engine_symbols& e);

// Reads the archives of kit.engine_libraries and kit_course (readelf in the sandbox: the same
// reader as a student's objects) and compiles the probes into probe_dir (trusted, with the
// driver's include path). Throws std::runtime_error when a probe does not compile or an archive
// cannot be read.
engine_symbols read_engine_symbols(const manifest& kit, const toolchain& tools, const kit_headers& headers,
                                   const std::filesystem::path& probe_dir, int jobs, const sandbox& box);

struct engine_call {
  std::string name;    // demangled
  std::string folder;  // "framework/exact"
};

// The engine names an object calls (see above), sorted by name.
std::vector<engine_call> engine_calls(const object_symbols& object, const engine_symbols& engine);

// The feedback: "Your <file> uses rst::sample_bilinear(...), which framework/pipeline/ defines:
// ... not part of the student API ...".
std::string engine_calls_text(const std::string& file, const std::vector<engine_call>& calls);

}  // namespace grader
