#pragma once

// An assignment's rubric file (grader/rubrics/<a>.json): the course's rows, in the handout's
// order, each with its title, its points and what its tests check; and the conventions, rules that
// the kit checks but a course may not teach (the top-left tie rule), each worth what the file says
// of its row's points. The tests carry the points; a row's points must be the sum of its tests'
// points, after the conventions have weighed them, so that the handout's table, generated from
// both (kit/rubric.h), can never disagree with what the grader scores.

#include <filesystem>
#include <string>
#include <vector>

#include "evaluation/data/test_spec.h"

namespace grader {

struct rubric_row {
  std::string id;      // the value of the tests' "rubric" field: "format", "A2T1", "A2T2 z-buffer", ...
  std::string title;   // what the handout shows
  std::string checks;  // what its tests check, in a few words
  double points = 0;
  bool bonus = false;
};

// A rule whose tests (marked "convention": "<id>") carry `points` of their row's points together,
// in proportion to the points their files give them; the row's other tests share the rest in
// proportion to theirs. With "points": 0 (the default of the kit's rubrics for the top-left rule) a
// solution that follows another consistent rule loses nothing, and a failed test of the
// convention says why in `feedback`.
//
// Or a convention recognised by a model ("share" instead of "row" and "points"): the course
// skeleton's way of doing a step the kit's handout asks to do otherwise (A3's eye at (0, 0, 10),
// ...). Its id is a mistake model's (convention_models() in evaluation/mistakes.h); in every test
// whose models include it, a solution that follows it is scored against the model's output and
// keeps 1 - share of the test's points (evaluation/conventions.h); with "accept": true it keeps
// them all.
struct rubric_convention {
  std::string id;        // "top-left", "course_eye_position"
  std::string title;     // "the top-left tie rule": what the handout and the feedback call it
  std::string row;       // the rubric row its tests are in (a convention of tests)
  double points = 0;
  std::string feedback;  // said to a student whose solution fails one of its tests
  bool by_model = false;  // recognised by a model: share and accept apply, row and points do not
  double share = 0;       // of each test's points, lost by a solution that follows it (0..1)
  bool accept = false;    // the course accepts it in full: nothing is lost
};

struct rubric {
  std::filesystem::path file;
  std::vector<rubric_row> rows;
  std::vector<rubric_convention> conventions;
};

// Throws spec_error naming the file and the field.
rubric load_rubric(const std::filesystem::path& file);

// The tests' points as the rubric's conventions weigh them, and each convention test's note (its
// feedback and what the rubric counts it for). Throws spec_error, naming the file and the field,
// when a test names a convention the rubric does not have, a convention's tests are not all in its
// row, its points exceed the row's, or the row's other tests have no points to share the rest.
void weigh_conventions(std::vector<test_spec>& tests, const rubric& r);

}  // namespace grader
