// Every shipped test file, run through the reference driver: the reference scores full marks
// against itself (and agrees with the geometry wherever a pixel is classified), and every mistake
// model's input runs. That the untouched stubs score nothing on any test (so every test can fail)
// is tests/grader/cli/grading_tests.cpp's, through the whole grader.
#include <catch2/catch.hpp>

#include "support/assignments.h"

using namespace grader_test;
using Catch::Matchers::Contains;

namespace {

void check_reference_scores_full_marks(const std::string& a) {
  temp_dir dir("reference_" + a);
  for (const grader::test_spec& t : tests_of(a)) {
    if (grader::is_build_test(t)) continue;
    INFO(t.file.string());
    const reference_run ref = run_reference(reference_driver(a), t, dir.path);
    for (size_t i = 0; i < ref.mistakes.size(); ++i)
      if (!ref.mistake_outs[i].empty()) {
        INFO("mistake model " << ref.mistakes[i].id);
        CHECK(fs::exists(ref.mistake_outs[i] / "output.json"));
      }
    const grader::evaluation ev =
        grader::evaluate(t, ref.expected, ref.expected, ref.mistakes, ref.mistake_outs, dir.path / "images");
    INFO(ev.message);
    CHECK(ev.fraction == 1);
    CHECK_FALSE(ev.mistake);
    CHECK_THAT(ev.message, !Contains("note:") && !Contains("fault of the grader"));
  }
}

}  // namespace

// One test case per assignment, so that CTest runs them side by side.
TEST_CASE("the reference scores full marks on every test of a0, and its mistake models run", "[grader][reference]") {
  check_reference_scores_full_marks("a0");
}
TEST_CASE("the reference scores full marks on every test of a1, and its mistake models run", "[grader][reference]") {
  check_reference_scores_full_marks("a1");
}
TEST_CASE("the reference scores full marks on every test of a2, and its mistake models run", "[grader][reference]") {
  check_reference_scores_full_marks("a2");
}
TEST_CASE("the reference scores full marks on every test of a3, and its mistake models run", "[grader][reference]") {
  check_reference_scores_full_marks("a3");
}
