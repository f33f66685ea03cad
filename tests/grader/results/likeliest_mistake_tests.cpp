// The mistakes settled once every test is graded (grader/results/likeliest_mistake.h): a blank
// output names the blank model that another test of its task names alone, and nothing otherwise.
#include <catch2/catch.hpp>

#include "results/likeliest_mistake.h"

using namespace grader;

namespace {

test_result result(const std::vector<std::string>& tasks, test_status status) {
  test_result r;
  r.spec.tasks = tasks;
  r.status = status;
  r.output = "Nothing was drawn.\n";
  return r;
}

const named_mistake negated{"projection_negated", "the matrix times -1"};
const named_mistake opengl{"opengl_projection", "OpenGL's matrix"};

}  // namespace

TEST_CASE("a blank wireframe names the blank model that a matrix test of its task names alone", "[grader][results]") {
  test_result wireframe = result({"A1T1", "A1T2"}, test_status::failed);
  wireframe.blank_mistakes = {negated, opengl};
  test_result matrix = result({"A1T2"}, test_status::failed);
  matrix.mistakes = {negated};
  matrix.mistake = negated.id;
  std::vector<test_result> tests{wireframe, matrix};
  settle_mistakes(tests);
  REQUIRE(tests[0].mistake == std::optional<std::string>("projection_negated"));
  REQUIRE(tests[0].mistakes.size() == 1);
  CHECK(tests[0].output.find("Mistake (projection_negated): the matrix times -1") != std::string::npos);
  CHECK(tests[0].output.find("other tests of A1T2 show projection_negated") != std::string::npos);
}

TEST_CASE("a blank output names nothing when no other test names a blank model alone", "[grader][results]") {
  SECTION("no other test names one (the stub draws nothing, and its matrix is no model)") {
    test_result wireframe = result({"A1T1", "A1T2"}, test_status::failed);
    wireframe.blank_mistakes = {negated, opengl};
    std::vector<test_result> tests{wireframe, result({"A1T2"}, test_status::failed)};
    settle_mistakes(tests);
    CHECK(!tests[0].mistake);
    CHECK(tests[0].output == "Nothing was drawn.\n");
  }
  SECTION("other tests name both, each alone: which one is not known") {
    test_result wireframe = result({"A1T2"}, test_status::failed);
    wireframe.blank_mistakes = {negated, opengl};
    test_result a = result({"A1T2"}, test_status::failed), b = a;
    a.mistakes = {negated};
    b.mistakes = {opengl};
    std::vector<test_result> tests{wireframe, a, b};
    settle_mistakes(tests);
    CHECK(!tests[0].mistake);
  }
  SECTION("a test of another task names it") {
    test_result wireframe = result({"A1T2"}, test_status::failed);
    wireframe.blank_mistakes = {negated};
    test_result other = result({"A1T3"}, test_status::failed);
    other.mistakes = {negated};
    std::vector<test_result> tests{wireframe, other};
    settle_mistakes(tests);
    CHECK(!tests[0].mistake);
  }
}
