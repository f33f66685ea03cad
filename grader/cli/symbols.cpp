#include "symbols.h"

#include <sstream>
#include <stdexcept>

namespace grader {

object_symbols read_symbols(const std::filesystem::path& object, const sandbox& box) {
  const sandbox_mount file{object, "/obj/" + object.filename().string(), false};
  sandbox_request request;
  request.argv = {"/usr/bin/readelf", "--syms", "--wide", box.visible(file)};
  request.mounts = {file};
  request.limits.wall_s = 30;
  request.limits.cpu_s = 20;
  request.limits.address_space = 1ull << 30;
  request.limits.processes = 4;
  request.limits.memory = 1ull << 30;
  request.limits.capture_bytes = 8u << 20;
  const sandbox_outcome outcome = box.run(request);
  if (outcome.what == sandbox_outcome::kind::not_started) throw std::runtime_error("readelf " + outcome.describe());
  object_symbols symbols;
  if (!outcome.ok()) return symbols;
  // "   Num:    Value          Size Type    Bind   Vis      Ndx Name": nm -P -g's U for an
  // undefined global, T, D, B, R for a defined one (not weak, not an ifunc, not absolute or common).
  std::istringstream lines(outcome.out);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    std::string num, value, size, type, bind, visibility, section, name;
    if (!(fields >> num >> value >> size >> type >> bind >> visibility >> section >> name)) continue;
    if (num.size() < 2 || num.back() != ':' || bind != "GLOBAL") continue;
    if (section == "UND") {
      symbols.undefined.insert(name);
    } else if (section.find_first_not_of("0123456789") == std::string::npos && type != "IFUNC") {
      symbols.defined.insert(name);
    }
  }
  return symbols;
}

}  // namespace grader
