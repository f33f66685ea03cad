#include "precompiled_header.h"

#include <fstream>

namespace grader {

std::string pch_text(const std::vector<std::string>& includes) {
  std::string text =
      "// Precompiled for the grader's compiles of task files (grader/toolchain/precompiled_header.h).\n"
      "#include <Eigen/Dense>\n#include <algorithm>\n#include <array>\n#include <cmath>\n#include <functional>\n"
      "#include <map>\n#include <string>\n#include <tuple>\n#include <vector>\n";
  for (const std::string& header : includes) text += "#include \"" + header + "\"\n";
  return text;
}

std::set<std::string> quoted_includes(const std::filesystem::path& source) {
  std::set<std::string> names;
  std::ifstream lines(source);
  for (std::string line; std::getline(lines, line);) {
    size_t at = line.find_first_not_of(" \t");
    if (at == std::string::npos || line[at] != '#') continue;
    at = line.find_first_not_of(" \t", at + 1);
    if (at == std::string::npos || line.compare(at, 7, "include") != 0) continue;
    const size_t open = line.find_first_not_of(" \t", at + 7);
    if (open == std::string::npos || line[open] != '"') continue;
    const size_t close = line.find('"', open + 1);
    if (close != std::string::npos) names.insert(line.substr(open + 1, close - open - 1));
  }
  return names;
}

std::string pch_for(const std::vector<precompiled_header>& pchs, const std::filesystem::path& source) {
  const std::set<std::string> included = quoted_includes(source);
  const precompiled_header* best = nullptr;
  for (const precompiled_header& p : pchs) {
    bool all = true;
    for (const std::string& header : p.includes) all = all && included.count(header) > 0;
    if (all && (!best || p.includes.size() > best->includes.size())) best = &p;
  }
  return best ? best->header : "";
}

}  // namespace grader
