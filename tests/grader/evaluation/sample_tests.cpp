// The bundled sample submissions (grader/samples/<a>/<name>/), each test linked as the grader
// links it (the sample's file for the tasks the test names, the reference's for the rest): the
// correct samples score full marks; each mistake sample loses exactly the tests listed here, and
// each of those names its mistake.
#include <catch2/catch.hpp>
#include <regex>
#include <set>

#include "support/assignments.h"

using namespace grader_test;

namespace {

struct expectation {
  std::string assignment, sample;
  std::string mistake;  // named on every lost test ("" for a correct sample)
  std::string lost;     // regex of the ids of the tests it loses
};

const std::vector<expectation>& expectations() {
  static const std::vector<expectation> e{
      {"a0", "correct", "", ""},
      {"a1", "correct", "", ""},
      {"a1", "positive_near_far", "positive_near_far", "a1t2-.*|a1-render-.*"},
      {"a1", "degrees_as_radians", "degrees_as_radians", "a1t1-.*|a1-render-(20|minus-35|150|camera)"},
      {"a1", "transposed_rotation", "transposed_rotation", "a1t1-.*|a1-render-(20|minus-35|150|camera)"},
      {"a2", "correct", "", ""},
      {"a2", "depth_reversed", "depth_reversed", "a2t2-depth-.*|a2t2-course-scene"},
      {"a2", "one_winding", "clockwise_rejected", "a2t1-(cw|cw-edges|subpixel|shared-edges|shared-edge-centres)"},
      {"a2", "half_pixel_off", "half_pixel_off",
       "a2t2-(small|clockwise|clockwise-small|thin|offscreen|partly-offscreen|image-size|pixel-centres|"
       "integer-vertices|interpolated-depth|course-scene|behind-camera|seams-grid|seams-fan|depth-.*)"},
      {"a2", "black_edges", "msaa_black_edges",
       "a2t3-(shared-edge|overlap|intersecting|scene|rectangle-seam|crossing-red-first|crossing-blue-first)"},
      {"a3", "correct", "", ""},
      {"a3", "affine_interpolation", "affine_interpolation", "a3t1-(grazing-plane|perspective-colours|normals)"},
      {"a3", "missing_normalisation", "missing_normalisation", "a3t2-.*"},
      {"a3", "half_vector_wrong", "half_vector_wrong", "a3t2-(sphere|highlights)"},
      {"a3", "specular_unclamped", "specular_unclamped", "a3t2-facing-away"},
  };
  return e;
}

}  // namespace

TEST_CASE("every sample folder has its expectations, a README and only task files", "[grader][samples]") {
  std::set<std::string> listed;
  for (const expectation& e : expectations()) listed.insert(e.assignment + "/" + e.sample);
  for (const std::string& a : assignments())
    for (const auto& entry : fs::directory_iterator(fs::path(GRADER_SAMPLES_DIR) / a)) {
      const std::string name = a + "/" + entry.path().filename().string();
      INFO(name);
      CHECK(listed.count(name) == 1);
      CHECK(fs::exists(entry.path() / "README.md"));
      for (const auto& file : fs::directory_iterator(entry.path())) {
        const std::string f = file.path().filename().string();
        if (f == "README.md") continue;
        INFO(f);
        CHECK(fs::exists(fs::path(GRADER_TESTS_DIR) / ".." / ".." / "assignments" / a / f));
      }
    }
}

TEST_CASE("each sample loses exactly the tests of its mistake, and they name it", "[grader][samples][variants]") {
  for (const std::string& a : assignments()) {
    temp_dir dir("samples_" + a);
    const std::vector<grader::test_spec> tests = tests_of(a);
    std::vector<reference_run> refs;
    for (const grader::test_spec& t : tests) refs.push_back(run_reference(reference_driver(a), t, dir.path));
    for (const expectation& e : expectations()) {
      if (e.assignment != a) continue;
      const std::regex lost(e.lost.empty() ? "$^" : e.lost);
      for (size_t i = 0; i < tests.size(); ++i) {
        const grader::test_spec& t = tests[i];
        if (grader::is_build_test(t)) continue;
        INFO(a << "/" << e.sample << " on " << t.id);
        const grader::evaluation ev = grade(variant(a, e.sample, t), t, refs[i], dir.path, e.sample);
        INFO(ev.message);
        if (std::regex_match(t.id, lost)) {
          CHECK(ev.fraction < 1);
          CHECK(ev.mistake.value_or("(none)") == e.mistake);
        } else {
          CHECK(ev.fraction == 1);
        }
      }
    }
  }
}

// Not run by default: `grader_evaluation_tests "[show]"` prints what each lost test tells a student.
TEST_CASE("show the feedback of every sample's lost tests", "[.][show][variants]") {
  for (const std::string& a : assignments()) {
    temp_dir dir("show_" + a);
    const std::vector<grader::test_spec> tests = tests_of(a);
    for (const grader::test_spec& t : tests) {
      if (grader::is_build_test(t)) continue;
      const reference_run ref = run_reference(reference_driver(a), t, dir.path);
      for (const expectation& e : expectations()) {
        if (e.assignment != a) continue;
        const grader::evaluation ev = grade(variant(a, e.sample, t), t, ref, dir.path, e.sample);
        if (ev.fraction < 1)
          WARN("== " << a << "/" << e.sample << " on " << t.id << ": " << ev.fraction << "\n" << ev.message);
      }
    }
  }
}
