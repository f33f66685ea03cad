#pragma once

// Test support: the assignments, their tests, and their reference drivers.

#include <map>
#include <string>
#include <vector>

#include "run_driver.h"

namespace grader_test {

inline const std::vector<std::string>& assignments() {
  static const std::vector<std::string> a{"a0", "a1", "a2", "a3"};
  return a;
}

inline fs::path reference_driver(const std::string& a) {
  static const std::map<std::string, fs::path> d{
      {"a0", A0_DRIVER}, {"a1", A1_DRIVER}, {"a2", A2_DRIVER}, {"a3", A3_DRIVER}};
  return d.at(a);
}

inline std::vector<grader::test_spec> tests_of(const std::string& a) {
  return grader::load_tests({fs::path(GRADER_TESTS_DIR) / a}, a);
}

}  // namespace grader_test
