#include "symbols.h"

#include <sstream>
#include <stdexcept>

namespace grader {

namespace {

constexpr std::size_t listing_cap = 8u << 20;

// "Symbol table '.symtab' contains 12 entries:" -> 12; -1 for any other line.
long table_size(const std::string& line) {
  const std::string head = "Symbol table '", tail = " entries:";
  if (line.rfind(head, 0) != 0) return -1;
  const size_t contains = line.find("' contains ");
  if (contains == std::string::npos || line.size() < tail.size() ||
      line.compare(line.size() - tail.size(), tail.size(), tail) != 0)
    return -1;
  const std::string count = line.substr(contains + 11, line.size() - tail.size() - contains - 11);
  if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stol(count);
}

}  // namespace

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
  request.limits.capture_bytes = listing_cap;
  const sandbox_outcome outcome = box.run(request);
  if (outcome.what == sandbox_outcome::kind::not_started) throw std::runtime_error("readelf " + outcome.describe());
  if (!outcome.ok()) {
    std::string said = outcome.err.substr(0, 300);
    while (!said.empty() && (said.back() == '\n' || said.back() == ' ')) said.pop_back();
    throw std::runtime_error("readelf " + outcome.describe() + (said.empty() ? "" : ": " + said));
  }
  if (outcome.out_truncated) {
    throw std::runtime_error("readelf's listing of it is longer than the " + std::to_string(listing_cap >> 20) +
                             " MiB the grader reads");
  }
  // "   Num:    Value          Size Type    Bind   Vis      Ndx Name": nm -P -g's T, D, B, R for a
  // strong global definition. The name is the rest of the line.
  object_symbols symbols;
  long expected = 0, listed = 0;
  std::istringstream lines(outcome.out);
  for (std::string line; std::getline(lines, line);) {
    const long size_of_table = table_size(line);
    if (size_of_table >= 0) {
      expected += size_of_table;
      continue;
    }
    std::istringstream fields(line);
    std::string num, value, size, type, bind, visibility, section;
    if (!(fields >> num >> value >> size >> type >> bind >> visibility >> section)) continue;
    if (num.size() < 2 || num.back() != ':' || num.find_first_not_of("0123456789") != num.size() - 1) continue;
    ++listed;
    std::string name;
    std::getline(fields >> std::ws, name);
    if (name.empty()) continue;
    symbols.named.insert(name);
    if (name.find('@') != std::string::npos) symbols.named.insert(name.substr(0, name.find('@')));
    const bool in_section = section.find_first_not_of("0123456789") == std::string::npos;
    if (bind == "GLOBAL" && in_section && type != "IFUNC") symbols.defined.insert(name);
    if (bind == "WEAK" && in_section) symbols.weak.insert(name);
    if (section == "UND") symbols.undefined.insert(name);
  }
  if (listed != expected) {
    throw std::runtime_error("readelf listed " + std::to_string(listed) + " symbols of the " +
                             std::to_string(expected) + " its symbol table holds");
  }
  return symbols;
}

}  // namespace grader
