#pragma once

// Comparing a driver's raw outputs with the reference's: the trusted side of grading.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "evaluation/data/test_spec.h"

namespace grader {

// A classic mistake as a model (docs/instructors/grader.md): the reference driver run on `input` (a
// transformed copy of the test's input), or, when `input` is null, a transformation of the
// reference's output that evaluate() applies itself.
struct mistake_model {
  std::string id;           // "depth_reversed", "rotated_180", ...
  std::string description;  // the sentence a student reads: what the mistake is and how to fix it
  nlohmann::json input;     // null: no reference run needed
  // The model differs from the right answer in the depth buffer alone (the course's w_reciprocal
  // depth): it is told apart, and matched, with the test's depth check, which other models skip.
  bool in_depth = false;
};

// The mistakes worth checking for this test (by its tasks and input kind).
std::vector<mistake_model> mistakes_for(const test_spec& test);

struct image_triple {  // PNG files written into the report folder
  std::filesystem::path yours, expected, difference;
};

struct named_mistake {
  std::string id, description;
};

struct evaluation {
  double fraction = 0;             // in [0, 1]; the score is fraction * points
  std::string message;             // numbers, ASCII rasters for tiny cases, what went wrong
  std::optional<std::string> mistake;  // the id of the recognised mistake, if any (the first of `mistakes`)
  // The mistakes whose models explain the output best, equally well (a test may not tell two apart:
  // with the nearer triangle drawn first, "no depth test" and "depth reversed" draw the same).
  std::vector<named_mistake> mistakes;
  // Of a blank output (nothing drawn, every answer false or 0): the models that are blank too. A
  // blank output cannot be told from work not done, so they are named only when another test of
  // the same task names one of them alone (grader/results/likeliest_mistake.h).
  std::vector<named_mistake> blank_mistakes;
  std::vector<image_triple> images;
};

// The message's lines that name the mistakes: "Mistake (id): description" for one; for several,
// that the test cannot tell them apart, and each.
std::string mistake_lines(const std::vector<named_mistake>& mistakes);

// student_out / expected_out: the folders the driver wrote. mistake_outs[i] holds the reference
// driver's outputs for mistakes[i] (empty path for output-only models). Images for the report go
// into image_dir, named after the test id. Never throws for bad student output: a missing file,
// a wrong size, NaN, malformed JSON are a failed test with a message that says which.
evaluation evaluate(const test_spec& test, const std::filesystem::path& student_out,
                    const std::filesystem::path& expected_out, const std::vector<mistake_model>& mistakes,
                    const std::vector<std::filesystem::path>& mistake_outs, const std::filesystem::path& image_dir);

// Added by the evaluation side. A test of input kind "build" (the rubric's "submission format"
// row) runs no driver: it passes, with full credit, exactly when every task file of the submission
// compiled and the drivers linked. The infrastructure calls this for such tests instead of
// evaluate() (which answers a build test with fraction 0 and a message saying so). When the
// submission holds none of the task files (the stubs took their place), `all_missing` lists them:
// nothing of the student's was built, and the test fails, naming them.
evaluation evaluate_build(const test_spec& test, bool build_ok, const std::string& build_log,
                          const std::vector<std::string>& all_missing = {});
inline bool is_build_test(const test_spec& test) { return test.input.value("kind", "") == "build"; }

}  // namespace grader
