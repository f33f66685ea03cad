// The bundled sample submissions (grader/samples/<a>/<name>/): each folder holds a README that
// says what it should lose ("It should lose ..."), and task files only; a mistake sample only the
// files it changes (the grader overlays it on correct/, grader/grading/sample_overlay.h). What each
// sample scores through the whole grader, against its README, is tests/grader/cli/grading_tests.cpp's.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "support/assignments.h"

using namespace grader_test;

TEST_CASE("every sample folder has a README that says what it loses, and only task files", "[grader][samples]") {
  size_t samples = 0;
  for (const std::string& a : assignments())
    for (const auto& entry : fs::directory_iterator(fs::path(GRADER_SAMPLES_DIR) / a)) {
      INFO(a << "/" << entry.path().filename().string());
      REQUIRE(entry.is_directory());
      ++samples;
      REQUIRE(fs::exists(entry.path() / "README.md"));
      std::ostringstream readme;
      readme << std::ifstream(entry.path() / "README.md").rdbuf();
      CHECK(readme.str().find("It should lose") != std::string::npos);
      for (const auto& file : fs::directory_iterator(entry.path())) {
        const std::string f = file.path().filename().string();
        if (f == "README.md") continue;
        INFO(f);
        CHECK(fs::exists(fs::path(GRADER_TESTS_DIR) / ".." / ".." / "assignments" / a / f));
      }
    }
  CHECK(samples >= 4);
}

TEST_CASE("a mistake sample holds only the task files it changes from correct/", "[grader][samples]") {
  for (const std::string& a : assignments()) {
    const fs::path samples = fs::path(GRADER_SAMPLES_DIR) / a;
    REQUIRE(fs::is_directory(samples / "correct"));
    for (const auto& entry : fs::directory_iterator(samples)) {
      if (entry.path().filename() == "correct") continue;
      INFO(a << "/" << entry.path().filename().string());
      size_t changed = 0;
      for (const auto& file : fs::directory_iterator(entry.path())) {
        const std::string f = file.path().filename().string();
        if (f == "README.md") continue;
        INFO(f);
        std::ostringstream mine, correct;
        mine << std::ifstream(file.path()).rdbuf();
        correct << std::ifstream(samples / "correct" / f).rdbuf();
        CHECK(mine.str() != correct.str());  // a file identical to correct/'s is left out
        ++changed;
      }
      CHECK(changed >= 1);
    }
  }
}
