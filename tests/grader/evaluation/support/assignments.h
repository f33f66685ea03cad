#pragma once

// Test support: the assignments, their tests, and their reference drivers.

#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "run_driver.h"

namespace grader_test {

// The build's assignments (CMake's KIT_ASSIGNMENTS), in order, each with its reference driver:
// GRADER_REFERENCE_DRIVERS is "a0=<driver>,a1=<driver>,...".
inline const std::vector<std::pair<std::string, fs::path>>& reference_drivers() {
  static const std::vector<std::pair<std::string, fs::path>> d = [] {
    std::vector<std::pair<std::string, fs::path>> list;
    std::istringstream in(GRADER_REFERENCE_DRIVERS);
    for (std::string item; std::getline(in, item, ',');) {
      const size_t eq = item.find('=');
      list.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    }
    return list;
  }();
  return d;
}

inline const std::vector<std::string>& assignments() {
  static const std::vector<std::string> a = [] {
    std::vector<std::string> names;
    for (const auto& [name, driver] : reference_drivers()) names.push_back(name);
    return names;
  }();
  return a;
}

inline fs::path reference_driver(const std::string& a) {
  for (const auto& [name, driver] : reference_drivers())
    if (name == a) return driver;
  throw std::invalid_argument("no reference driver of " + a);
}

inline std::vector<grader::test_spec> tests_of(const std::string& a) {
  return grader::load_tests({fs::path(GRADER_TESTS_DIR) / a}, a);
}

}  // namespace grader_test
