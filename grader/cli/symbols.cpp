#include "symbols.h"

#include <sstream>
#include <stdexcept>

namespace grader {

object_symbols read_symbols(const std::filesystem::path& object, const sandbox& box) {
  const sandbox_mount file{object, "/obj/" + object.filename().string(), false};
  sandbox_request request;
  request.argv = {"/usr/bin/nm", "-P", "-g", box.visible(file)};
  request.mounts = {file};
  request.limits.wall_s = 30;
  request.limits.cpu_s = 20;
  request.limits.address_space = 1ull << 30;
  request.limits.processes = 4;
  request.limits.capture_bytes = 8u << 20;
  const sandbox_outcome outcome = box.run(request);
  if (outcome.what == sandbox_outcome::kind::not_started) throw std::runtime_error("nm " + outcome.describe());
  object_symbols symbols;
  if (!outcome.ok()) return symbols;
  std::istringstream lines(outcome.out);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    std::string name, type;
    if (!(fields >> name >> type) || type.size() != 1) continue;
    const char t = type[0];
    if (t == 'U') {
      symbols.undefined.insert(name);
    } else if (t == 'T' || t == 'D' || t == 'B' || t == 'R' || t == 'G' || t == 'S') {
      symbols.defined.insert(name);
    }
  }
  return symbols;
}

}  // namespace grader
