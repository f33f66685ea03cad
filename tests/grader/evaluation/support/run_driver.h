#pragma once

// Test support: running a driver on a test's input, as the grader does (without the sandbox), and
// grading one variant against the reference with every mistake model.

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evaluation/evaluation.h"
#include "evaluation/data/test_spec.h"

namespace grader_test {

namespace fs = std::filesystem;

// A fresh folder under the system's temporary folder, removed when the object goes.
struct temp_dir {
  fs::path path;
  explicit temp_dir(const std::string& name) {
    path = fs::temp_directory_path() / ("grader_eval_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~temp_dir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  temp_dir(const temp_dir&) = delete;
  temp_dir& operator=(const temp_dir&) = delete;
};

// Runs `driver input out` with stdout and stderr into out/../<name>.log; returns the exit status.
inline int run_driver(const fs::path& driver, const nlohmann::json& input, const fs::path& out) {
  fs::remove_all(out);
  fs::create_directories(out.parent_path());
  const fs::path input_file = out.string() + ".input.json";
  std::ofstream(input_file) << input.dump();
  const fs::path log = out.string() + ".log";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    ::execl(driver.c_str(), driver.c_str(), input_file.c_str(), out.c_str(), static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

inline nlohmann::json driver_input(const grader::test_spec& t) {
  nlohmann::json in = t.input;
  in["id"] = t.id;
  return in;
}

// The reference's outputs of one test and of its mistake models, computed once.
struct reference_run {
  fs::path expected;
  std::vector<grader::mistake_model> mistakes;
  std::vector<fs::path> mistake_outs;
};

inline reference_run run_reference(const fs::path& reference_driver, const grader::test_spec& t, const fs::path& dir) {
  reference_run r;
  r.expected = dir / (t.id + "_expected");
  run_driver(reference_driver, driver_input(t), r.expected);
  r.mistakes = grader::mistakes_for(t);
  for (size_t i = 0; i < r.mistakes.size(); ++i) {
    if (r.mistakes[i].input.is_null()) {
      r.mistake_outs.emplace_back();
      continue;
    }
    const fs::path out = dir / (t.id + "_mistake_" + std::to_string(i));
    run_driver(reference_driver, r.mistakes[i].input, out);
    r.mistake_outs.push_back(out);
  }
  return r;
}

inline grader::evaluation grade(const fs::path& driver, const grader::test_spec& t, const reference_run& ref,
                                const fs::path& dir, const std::string& label) {
  const fs::path out = dir / (t.id + "_" + label);
  run_driver(driver, driver_input(t), out);
  return grader::evaluate(t, out, ref.expected, ref.mistakes, ref.mistake_outs, dir / "images");
}

inline std::string join_tasks(const std::vector<std::string>& tasks) {
  std::string s;
  for (const std::string& t : tasks) s += (s.empty() ? "" : "-") + t;
  return s;
}

}  // namespace grader_test
