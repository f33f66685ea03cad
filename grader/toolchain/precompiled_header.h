#pragma once

// The precompiled headers of the grader's compiles (docs/instructors/performance.md#the-grader). The common one
// holds Eigen and the standard headers every task file uses. A larger one adds the kit headers a
// stub includes (for A2's rasterizers: a2.h, barycentric.h and rasterizer.h, which bring in
// OpenCV's core through texture.h); a file gets the largest whose kit headers it includes itself,
// so that it sees nothing it would not see without one.

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace grader {

struct precompiled_header {
  std::string header;                 // relative to the kit headers' folder: "pch/kit_pch.h"
  std::vector<std::string> includes;  // the kit headers it holds, in the stub's order; none for the common one
};

// The common header's text, and one that adds `includes` (each as #include "...").
std::string pch_text(const std::vector<std::string>& includes = {});

// The names of the file's #include "..." lines (none when it cannot be read).
std::set<std::string> quoted_includes(const std::filesystem::path& source);

// The header for `source` among `pchs` (the common one first): the one with the most kit
// headers, all of them included by the source; empty when there are none.
std::string pch_for(const std::vector<precompiled_header>& pchs, const std::filesystem::path& source);

}  // namespace grader
