#pragma once

// `grader package gradescope <assignment> -o autograder.zip`: the zip Gradescope's autograder
// takes (gradescope-autograders.readthedocs.io, "Autograder Specifications"). Its contents land in
// /autograder/source:
//   setup.sh         run once as root when Gradescope builds the image: installs the Debian
//                    packages, builds the grader in Release, makes the reference's expected
//                    outputs, closes the source folder and the reference's outputs to student code
//   run_autograder   run per submission: grades /autograder/submission into
//                    /autograder/results/results.json, and writes one with score 0 and a message
//                    when grading fails
//   assignment       the assignment's name
//   kit/             the sources the build needs (as the student kit's build: build_source_files),
//                    of assignments/ and reference/ only the folders of the assignment and of those
//                    upstream of it (the build configures the assignments it finds), the scene
//                    files (scenes/, which test files may name) and the assignment's test files,
//                    hidden ones included. No build trees, no samples.
// The scripts are grader/gradescope/; both take $AUTOGRADER_ROOT (default /autograder) so they can
// run in a folder that stands in for /autograder.

#include <cstdint>
#include <filesystem>
#include <string>

#include "common/manifest.h"

namespace grader {

struct gradescope_package {
  std::filesystem::path zip;
  std::size_t files = 0;        // in the zip
  std::uintmax_t zip_bytes = 0;
};

// Writes `zip` (replacing it) with the zip tool (Debian package zip). Throws std::invalid_argument
// outside the instructor's repository or for an unknown assignment, std::runtime_error when zip fails
// or grader/kit/contents.json (kit_contents.h) is missing or malformed.
gradescope_package package_gradescope(const manifest& kit, const std::string& assignment,
                                      const std::filesystem::path& zip);

}  // namespace grader
