#pragma once

// What the tests of batches of runs share (driver_batch_tests.cpp, limits_tests.cpp): the names
// they use, whether bubblewrap (and so the runner) works here, and a run of hostile_program.cpp
// as a batch's job.

#include <string>
#include <vector>

#include "sandbox/driver_batch.h"
#include "sandbox/sandbox.h"

namespace batch_test {

using grader::batch_job;
using grader::driver_run;
using grader::sandbox;
using grader::sandbox_mode;
using kind = grader::sandbox_outcome::kind;

inline bool bubblewrap_works() { return sandbox::instance().mode() == sandbox_mode::bubblewrap; }

// A run of hostile_program with these arguments, and the test's CPU time limit.
inline batch_job hostile_job(const std::string& name, const std::vector<std::string>& args, double time_limit_s) {
  return {name, nlohmann::json{{"args", args}}, {time_limit_s, false}};
}

}  // namespace batch_test
