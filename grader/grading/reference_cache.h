#pragma once

// The reference side, built once and cached under <build>/grader-cache/<a>/<hash>/, where the
// hash covers reference/, framework/ (and its built archives), grader/drivers/, the assignments'
// headers and the manifest:
//   kit/        the headers a task file may include, and the precompiled header
//   obj/        the reference's object of every task file the assignment links, the driver's
//               objects, and the untouched stubs' objects (obj/stubs/)
//   bin/driver  the driver linked with every reference task file
//   probes/     the probes of the engine's and the course's headers (engine_calls.h); the
//               engine's names themselves are in build.json
//   runs/<h>/   the reference driver's outputs for one input (a test's, or a mistake model's),
//               content-addressed by a hash of that input, so a new or changed test file only
//               adds a run
// Other grader processes may build the same entry at the same time: a lock file serialises the
// build and every entry appears by an atomic rename. The content hashes of a run's outputs (in
// its outcome.json) and of the driver and objects (in build.json) are recorded when they are made
// and checked before use: what changed is named in a warning and made again.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "toolchain/engine_calls.h"
#include "toolchain/compile.h"
#include "common/manifest.h"
#include "sandbox/sandbox.h"

namespace grader {

struct reference_build {
  std::string assignment;
  std::string hash;
  std::filesystem::path dir;
  kit_headers headers;
  std::map<std::string, std::filesystem::path> task_objects;  // "<a>/<task file>" -> reference object
  std::map<std::string, std::set<std::string>> task_symbols;  // "<a>/<task file>" -> what it defines
  std::map<std::string, std::filesystem::path> stub_objects;  // "<task file>" -> the untouched stub's object
  std::vector<std::filesystem::path> common_objects;          // the driver's (and fill_not_linked's)
  std::filesystem::path driver;                               // linked with every reference task file
  engine_symbols engine;                                      // what a task file must not call (engine_calls.h)
  bool sanitize = false;
  // The student kit (no reference): the expected outputs shipped with it, grader/expected/<a>/
  // (<test id>/<run_key>/, written by grader export-kit); the build then holds only the headers
  // and the driver's objects, no task objects, stubs or reference driver.
  std::filesystem::path shipped;
};

// A fault of the grader's own side (the reference or a driver does not build or run): not the
// student's, so the grader stops with a non-zero status.
struct grader_fault : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string reference_hash(const manifest& kit, const std::string& assignment);

// Builds what is missing; `log` (may be null) hears what is being built.
reference_build prepare_reference(const manifest& kit, const toolchain& tools, const std::string& assignment, int jobs,
                                  const sandbox& box, std::ostream* log);

struct reference_run {
  std::filesystem::path out;  // the driver's output folder
  bool ok = false;
  std::string message;  // when not ok: what happened
};

// The name of the reference's outputs for one driver input (a test's, or a mistake model's).
std::string run_key(const nlohmann::json& input);

// The reference driver's outputs for `input` (already holding the test's id), run now if missing;
// in the student kit, the shipped ones (never run).
reference_run reference_outputs(const reference_build& build, const nlohmann::json& input, double time_limit_s,
                                const sandbox& box);

// The same for many inputs: the missing ones run in one batch (driver_batch.h).
std::vector<reference_run> reference_outputs(const reference_build& build, const std::vector<nlohmann::json>& inputs,
                                             const std::vector<double>& time_limits_s, const sandbox& box);

}  // namespace grader
