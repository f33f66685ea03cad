// The reference cache is the grader's own (issue 15, item 2): after a grading nothing in it
// belongs to the user student code runs as or is writable by it, and a cached file changed by
// hand (as a poisoning would) is found by its recorded hash, named in a warning and made again,
// so that a correct submission still scores full marks.

#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>

#include "common/atomic_file.h"
#include "commands/bench.h"
#include "grading_helpers.h"
#include "common/temp_dir.h"

using namespace grading_test;

namespace {

// What in the cache is not the grader's own, or may be written by group or others.
std::vector<std::string> not_the_graders(const fs::path& cache) {
  std::vector<std::string> found;
  for (auto it = fs::recursive_directory_iterator(cache); it != fs::recursive_directory_iterator(); ++it) {
    struct stat st;
    if (::lstat(it->path().c_str(), &st) != 0) continue;
    if (st.st_uid != ::geteuid() || st.st_gid != ::getegid()) {
      found.push_back(it->path().string() + " belongs to " + std::to_string(st.st_uid) + ":" + std::to_string(st.st_gid));
    } else if (!S_ISLNK(st.st_mode) && (st.st_mode & (S_IWGRP | S_IWOTH))) {
      found.push_back(it->path().string() + " is writable by group or others");
    }
  }
  return found;
}

// Every cached reference output of A2, changed: the insideTriangle answers inverted, the images
// black. Returns the files changed.
std::vector<fs::path> poison_outputs(const fs::path& cache) {
  std::vector<fs::path> poisoned;
  for (const auto& entry : fs::recursive_directory_iterator(cache)) {
    if (!entry.is_regular_file() || entry.path().parent_path().filename() != "out") continue;
    const fs::path file = entry.path();
    std::string content = grader::read_file(file);
    const std::string before = content;
    if (file.filename() == "output.json") {
      for (size_t at; (at = content.find("\"value\": true")) != std::string::npos;) content.replace(at, 13, "\"value\": 0");
      for (size_t at; (at = content.find("\"value\": false")) != std::string::npos;) content.replace(at, 14, "\"value\": true");
      for (size_t at; (at = content.find("\"value\": 0")) != std::string::npos;) content.replace(at, 10, "\"value\": false");
    } else if (file.extension() == ".f32") {
      content.assign(content.size(), '\0');
    }
    if (content == before) continue;
    ::chmod(file.c_str(), 0644);  // as its owner (root) may
    std::ofstream(file, std::ios::binary | std::ios::trunc) << content;
    poisoned.push_back(file);
  }
  return poisoned;
}

}  // namespace

TEST_CASE("integrity: after a grading nothing in the reference cache is the sandbox user's", "[grading][slow][integrity][no_asan]") {
  // no_asan: ownership does not depend on the build.
  if (::geteuid() != 0) {
    WARN("not root: student code runs as the grader's own user here, so there is nothing to hand back");
    return;
  }
  grader::temp_dir dir("cache-test-");
  grader::write_reference_submission(kit(), "a2", dir.path() / "submission");
  // A cache of its own, so that no other test's grading (CTest runs two at once) is caught
  // half-way, while its runs still belong to the sandbox's user.
  const fs::path cache = dir.path() / "cache";
  for (const std::vector<std::string>& mode : {std::vector<std::string>{}, rlimits}) {
    if (mode.empty() && !bubblewrap_works()) continue;
    INFO((mode.empty() ? "bubblewrap" : "rlimits"));
    std::vector<std::string> env = mode;
    env.push_back("GRADER_CACHE_DIR=" + cache.string());
    fs::remove_all(dir.path() / "out");
    const graded g = grade("a2", dir.path() / "submission", dir.path() / "out", env, five_a2_tests);
    CHECK(g.results["score"].get<double>() == Approx(max_score(g.results)));
    const std::vector<std::string> found = not_the_graders(cache);
    for (size_t k = 0; k < found.size() && k < 20; ++k) UNSCOPED_INFO(found[k]);
    CHECK(found.empty());
  }
}

TEST_CASE("integrity: a poisoned reference cache is found, named, made again, and costs no points", "[grading][slow][integrity][no_asan]") {
  // no_asan: the cache's checks do not depend on the build. The test poisons a cache of its own
  // ($GRADER_CACHE_DIR), not the build's, which other tests use at the same time.
  grader::temp_dir dir("cache-test-");
  const fs::path submission = dir.path() / "submission";
  grader::write_reference_submission(kit(), "a2", submission);
  const fs::path cache = dir.path() / "cache";
  const std::vector<std::string> env = {"GRADER_CACHE_DIR=" + cache.string()};
  const graded first = grade("a2", submission, dir.path() / "first", env, five_a2_tests);
  REQUIRE(first.results["score"].get<double>() == Approx(max_score(first.results)));

  const std::vector<fs::path> poisoned = poison_outputs(cache / "a2");
  REQUIRE(!poisoned.empty());
  const graded again = grade("a2", submission, dir.path() / "again", env, five_a2_tests);
  INFO("grader said:\n" << again.run.err);
  CHECK(again.results["score"].get<double>() == Approx(max_score(again.results)));
  CHECK(again.run.err.find("warning: the reference cache's ") != std::string::npos);
  size_t named = 0;
  for (const fs::path& file : poisoned) named += again.run.err.find(file.string()) != std::string::npos;
  CHECK(named > 0);

  // The driver changed (a byte added: it still runs): the entry is built again.
  fs::path driver;
  for (const auto& entry : fs::directory_iterator(cache / "a2")) {
    if (fs::exists(entry.path() / "bin" / "driver")) driver = entry.path() / "bin" / "driver";
  }
  REQUIRE(!driver.empty());
  std::ofstream(driver, std::ios::binary | std::ios::app) << '\n';
  const graded rebuilt = grade("a2", submission, dir.path() / "rebuilt", env, five_a2_tests);
  INFO("grader said:\n" << rebuilt.run.err);
  CHECK(rebuilt.run.err.find("warning: the reference cache's " + driver.string()) != std::string::npos);
  CHECK(rebuilt.run.err.find("building the reference again") != std::string::npos);
  CHECK(rebuilt.results["score"].get<double>() == Approx(max_score(rebuilt.results)));
  // Made again: the next grading finds nothing to warn about.
  const graded third = grade("a2", submission, dir.path() / "third", env, five_a2_tests);
  CHECK(third.run.err.find("warning: the reference cache's ") == std::string::npos);
}
