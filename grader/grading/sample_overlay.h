#pragma once

// The bundled sample submissions as overlays: each mistake sample (grader/samples/<a>/<mistake>/)
// holds only the task files it changes and its README; the grader stages the sibling correct/'s
// task files first and the sample's over them. Only a folder directly under the kit's own
// grader/samples/<a>/ (compared as canonical paths, the kit's root from the manifest) is
// overlaid, and only when graded as <a>: a student's folder anywhere else never is.

#include <filesystem>
#include <string>
#include <vector>

#include "common/manifest.h"

namespace grader {

// The folder a submission is overlaid on (<kit root>/grader/samples/<a>/correct), or an empty path
// when it is none: not a folder directly under the kit's grader/samples/<assignment.name>/, or
// correct/ itself, or no correct/ beside it.
std::filesystem::path sample_base(const std::filesystem::path& submission, const manifest& kit,
                                  const assignment_info& assignment);

// What intake reads for the folder `submission`: the submission itself, or, for a sample, a new
// folder `overlaid` holding its base's task files (those the sample holds no file of the name of)
// and the sample's files over them; then `notes` starts with "overlaid on grader/samples/<a>/correct".
std::filesystem::path overlay_sample(const std::filesystem::path& submission, const manifest& kit,
                                     const assignment_info& assignment, const std::filesystem::path& overlaid,
                                     std::vector<std::string>& notes);

}  // namespace grader
