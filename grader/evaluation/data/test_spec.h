#pragma once

// A grader test, as written in a test file (docs/instructors/grader.md). Tests are data: an instructor adds a
// test by adding a file under grader/tests/<assignment>/ (or a folder given with --tests).

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace grader {

// Gradescope's visibility values.
enum class visibility { visible, hidden, after_due_date, after_published };
std::string to_string(visibility v);

struct metric_spec {
  std::string kind;          // "matrix", "coverage", "image", "boolean", "values", "throws", "build"
  double full_credit_at = 0;   // errors up to this: full credit
  double zero_credit_at = 1;   // errors from this on: no credit; linear in between
  nlohmann::json params;     // the rest of the metric object (tolerances, thresholds, ...)
};

struct test_spec {
  std::filesystem::path file;  // where it was read from
  std::string assignment;      // "a0", "a1", "a2": the folder it lives in
  std::string id;              // unique within the assignment
  std::string name;            // shown to students; starts with the task id
  std::vector<std::string> tasks;  // task ids it exercises, e.g. {"A2T2"}
  double points = 0;
  grader::visibility visibility = visibility::hidden;
  double time_limit_s = 10;
  nlohmann::json input;        // handed to the driver as is (plus "id"); never holds expectations
  metric_spec metric;
  // Added by the evaluation side (optional in a file): the handout's rubric row the test scores
  // ("A2T2 coverage", "A2T2 z-buffer", "format", ...; default: the first task id, or "format" for
  // a build test), and whether its points are bonus (on top of the assignment's maximum).
  std::string rubric;
  bool bonus = false;
  // A rule a course may not teach, which the rubric file weighs ("convention": "top-left";
  // rubric_file.h): its id, and the note a failed test of it adds to its feedback.
  std::string convention;
  std::string convention_note;
  // The conventions the rubric file recognises by a model (rubric_file.h), by the model's id: the
  // share of the test's points a solution that follows one keeps (1 when the rubric accepts it),
  // and what the feedback calls it. Set for every test; the test's mistake models decide where
  // they apply (evaluation/conventions.h).
  struct model_convention {
    double keeps = 1;
    std::string title;
  };
  std::map<std::string, model_convention> model_conventions;
  // A "scene" input: what the driver draws of its scene (read at load time; scene_test_input.h).
  struct scene_drawing {
    bool filled = false;  // filled triangles; false: a wireframe
    int samples = 1;      // per pixel: 1, or 4 on the 2 x 2 grid
    size_t triangles = 0;
    int width = 0, height = 0;  // the image's size
  };
  std::optional<scene_drawing> scene;
};

// Of a test that draws: samples per pixel and the image's size, from the scene of a scene input
// (effects.msaa, width, height), else from the input's own fields.
int samples_per_pixel(const test_spec& t);
int image_width(const test_spec& t);
int image_height(const test_spec& t);

// A test file that cannot be used; the message names the file, the field and what was expected.
struct spec_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

test_spec load_test(const std::filesystem::path& file, const std::string& assignment);
// Every *.json under each folder (sorted by file name), for one assignment; ids must be unique.
std::vector<test_spec> load_tests(const std::vector<std::filesystem::path>& folders, const std::string& assignment);

}  // namespace grader
