// Conventions recognised by a model (grader/evaluation/data/rubric_file.h): what the rubric
// loader accepts and refuses, and that a solution following one is scored against its model and
// keeps 1 - share of a test's points, all of them when the rubric accepts the convention.
#include <catch2/catch.hpp>
#include <fstream>

#include "evaluation/data/rubric_file.h"
#include "evaluation/evaluation.h"
#include "evaluation/mistakes.h"
#include "support/outputs.h"

using namespace grader_test;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

json rubric_with(const json& conventions) {
  return {{"rows", {{{"id", "A3T2"}, {"title", "Blinn-Phong"}, {"points", 4}, {"checks", "points"}}}},
          {"conventions", conventions}};
}

json eye_convention() {
  return {{"id", "course_eye_position"},
          {"title", "the course skeleton's eye at (0, 0, 10)"},
          {"share", 0.1},
          {"feedback", "The course's eye."}};
}

grader::rubric load(const json& r) {
  temp_dir dir("rubric");
  std::ofstream(dir.path / "a3.json") << r.dump();
  return grader::load_rubric(dir.path / "a3.json");
}

std::string error_of(const json& r) {
  try {
    load(r);
  } catch (const grader::spec_error& e) {
    return e.what();
  }
  return "";
}

grader::test_spec phong_test() {
  return spec({{"id", "a3t2-x"},
               {"name", "A3T2 x"},
               {"tasks", {"A3T2"}},
               {"points", 4},
               {"input",
                {{"kind", "call"},
                 {"function", "phong_fragment_shader"},
                 {"calls", {{{0, 0, -3}, {0.5, 0.5, 0.5}, {0, 0, 1}}}}}},
               {"metric", {{"kind", "values"}, {"abs_tolerance", 0.5}, {"full_credit_at", 0}, {"zero_credit_at", 1}}}},
              "a3");
}

// The test graded with the student's output equal to the model of `model`'s, the reference's
// different: the other models have no output.
grader::evaluation graded_as(const grader::test_spec& t, const std::string& model) {
  const std::vector<grader::mistake_model> mistakes = grader::mistakes_for(t);
  temp_dir dir("conventions");
  const json expected = json::array({{{"value", {10, 10, 10}}}}), theirs = json::array({{{"value", {30, 20, 10}}}});
  write_calls(dir.path / "expected", expected);
  write_calls(dir.path / "yours", theirs);
  std::vector<fs::path> outs(mistakes.size());
  bool found = false;
  for (size_t i = 0; i < mistakes.size(); ++i) {
    if (mistakes[i].id != model) continue;
    outs[i] = dir.path / "model";
    write_calls(outs[i], theirs);
    found = true;
  }
  REQUIRE(found);
  return grader::evaluate(t, dir.path / "yours", dir.path / "expected", mistakes, outs, dir.path / "images");
}

}  // namespace

TEST_CASE("rubric: a convention recognised by a model has a share and may be accepted, and the loader checks it",
          "[grader][loader][conventions]") {
  const grader::rubric r = load(rubric_with(json::array({eye_convention()})));
  REQUIRE(r.conventions.size() == 1);
  CHECK(r.conventions[0].by_model);
  CHECK(r.conventions[0].share == Approx(0.1));
  CHECK_FALSE(r.conventions[0].accept);

  json c = eye_convention();
  c["id"] = "half_vector_wrong";  // a mistake, not a convention
  CHECK_THAT(error_of(rubric_with(json::array({c}))), Contains("conventions[0].id") && Contains("course_eye_position"));
  c = eye_convention();
  c["share"] = 1.5;
  CHECK_THAT(error_of(rubric_with(json::array({c}))), Contains("conventions[0].share"));
  c = eye_convention();
  c["accept"] = "yes";
  CHECK_THAT(error_of(rubric_with(json::array({c}))), Contains("conventions[0].accept"));
  c = eye_convention();
  c["row"] = "A3T2";
  CHECK_THAT(error_of(rubric_with(json::array({c}))), Contains("conventions[0].row"));
  // Every id convention_models() gives is accepted.
  for (const std::string& id : grader::convention_models()) {
    c = eye_convention();
    c["id"] = id;
    CHECK(error_of(rubric_with(json::array({c}))).empty());
  }
}

TEST_CASE("a solution that follows a convention keeps 1 - share of the points, all of them when it is accepted",
          "[grader][metric][conventions]") {
  // Without the rubric's convention: the model names it, and the test scores against the reference.
  const grader::test_spec plain = phong_test();
  const grader::evaluation without = graded_as(plain, "course_eye_position");
  CHECK(without.fraction == 0);
  CHECK(without.mistake.value_or("") == "course_eye_position");

  std::vector<grader::test_spec> tests{phong_test()};
  grader::weigh_conventions(tests, load(rubric_with(json::array({eye_convention()}))));
  REQUIRE(tests[0].model_conventions.count("course_eye_position"));
  const grader::evaluation shared = graded_as(tests[0], "course_eye_position");
  CHECK(shared.fraction == Approx(0.9));
  CHECK(shared.mistake.value_or("") == "course_eye_position");
  CHECK_THAT(shared.message, Contains("course skeleton's convention") && Contains("Scored against") &&
                                 Contains("keeps 90%"));
  // Another model that the rubric does not call a convention keeps nothing.
  CHECK(graded_as(tests[0], "half_vector_wrong").fraction == 0);

  json accepting = eye_convention();
  accepting["accept"] = true;
  std::vector<grader::test_spec> accepted{phong_test()};
  grader::weigh_conventions(accepted, load(rubric_with(json::array({accepting}))));
  const grader::evaluation full = graded_as(accepted[0], "course_eye_position");
  CHECK(full.fraction == 1);
  CHECK_THAT(full.message, Contains("accepts it in full"));
}
