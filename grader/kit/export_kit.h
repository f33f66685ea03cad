#pragma once

// `grader export-kit <dir>`: the student-facing repository, written from the instructor's one.
// It holds the framework, the assignments (stubs, apps, handouts), the scenes, the student docs,
// the build files and the grader's sources (which build `grader selftest` in "kit mode"), the
// public test files (those marked "visible") and the reference's outputs for them, computed now,
// in grader/expected/<a>/<test id>/<run key>/. It holds nothing of reference/, the hidden test
// files or their outputs, grader/samples/ (whole solutions), tests/ or the instructor docs; the
// export ends by scanning what it wrote for all of that (kit_scan.h). It adds the GitHub Actions
// workflow kit_workflow_path/selftest.yml: on each push, setup.sh, then grader selftest <a> for
// every assignment with public tests, one job each, report.html kept as an artifact. What it takes
// of the repository is listed in grader/kit/contents.json (kit_contents.h), read before it writes.

#include <cstdint>
#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "kit_contents.h"
#include "kit_scan.h"
#include "common/manifest.h"
#include "sandbox/sandbox.h"

namespace grader {

constexpr const char* kit_workflow_path = ".github/workflows";

struct kit_export {
  std::filesystem::path dir;
  std::size_t files = 0;
  std::uintmax_t bytes = 0;
  std::map<std::string, std::size_t> public_tests;  // per assignment
  kit_secrets secrets;                              // what the scan looked for
  std::vector<kit_leak> leaks;                      // empty for a kit fit to hand out
};

// The files the kit's build needs (contents.build_files that exist, contents.build_trees: the
// framework, the assignments, the grader's sources without its tests, samples and scripts),
// relative to the repository `root`: what the student kit and the Gradescope package
// (gradescope_package.h) both hold.
std::vector<std::string> build_source_files(const kit_contents& contents, const std::filesystem::path& root);

// The regular files under root/tree, relative to `root`, without hidden files (.git, ...) and
// without contents.left_out (grader/tests/, grader/samples/, grader/expected/, grader/gradescope/, ...).
std::vector<std::string> tree_files(const kit_contents& contents, const std::filesystem::path& root,
                                    const std::string& tree);

// Copies a file, creating the folders above `to`.
void copy_into(const std::filesystem::path& from, const std::filesystem::path& to);

// Writes the kit into `dir` (absent or empty). Throws std::invalid_argument outside the
// instructor's repository or for a non-empty `dir`, std::runtime_error naming the file and the
// field when grader/kit/contents.json is missing or malformed (before writing anything).
kit_export export_kit(const manifest& kit, const std::filesystem::path& dir, int jobs, const sandbox& box,
                      std::ostream* log);

}  // namespace grader
