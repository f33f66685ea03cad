#pragma once

// What the student kit holds of the repository, and the build's part of it that the Gradescope
// package takes too: the lists of grader/kit/contents.json, read at run time (each list there has
// an "about" saying what it is for). Paths are relative to the repository.

#include <filesystem>
#include <string>
#include <vector>

namespace grader {

struct kit_contents {
  std::filesystem::path file;            // where it was read
  std::vector<std::string> build_files;  // the build's files, each taken when it exists
  std::vector<std::string> build_trees;  // the build's folders, taken whole (less left_out)
  std::vector<std::string> kit_files;    // the kit's besides, each taken when it exists
  std::vector<std::string> kit_trees;    // the kit's folders besides
  std::vector<std::string> left_out;     // inside the trees: never taken, with all under them
  std::string kit_readme;                // shipped as the kit's README.md
  std::string kit_workflow;              // shipped as .github/workflows/selftest.yml
};

// root / "grader/kit/contents.json": the file of the repository at `root`.
std::filesystem::path kit_contents_file(const std::filesystem::path& root);

// Reads `file`. Throws std::runtime_error naming the file and the field when it cannot be read,
// is not JSON, or a field is missing or malformed (every list an object {"about": text, "paths":
// [relative paths]}, kit_readme and kit_workflow {"about": text, "path": relative path}).
kit_contents load_kit_contents(const std::filesystem::path& file);

// Whether `relative` is one of contents.left_out or inside one.
bool is_left_out(const kit_contents& contents, const std::string& relative);

}  // namespace grader
