#pragma once

// results.json in PrairieLearn's external-grader format (docs.prairielearn.com/externalGrading/,
// "Grading results"), made from the same grading_result as Gradescope's (results.h), with its
// scores: gradable, score (the points earned over the points possible, in [0, 1]; bonus points
// can make up for lost ones but never lift it above 1), message, output, images, and tests[] with
// name, description, points, max_points, message, output and images ({label, url} with PNG data:
// URLs). Nothing else is written.
//
// - A submission that could not be read (not a zip, a corrupt zip, too large) is "gradable":
//   false with its reason in "format_errors": PrairieLearn's docs reserve that for input that is
//   invalid or formatted incorrectly; it awards and takes no points and costs no attempt.
//   A file that does not compile is gradable: the tests of the other tasks still earn points.
// - PrairieLearn shows every test to the student and has no visibility setting, so a test that
//   is not "visible" shows its name and points only: no feedback, output or images.
// - PrairieLearn limits results.json to 1 MB: images are added test by test while they fit in
//   kPrairieLearnImageBytes (the rest are named as left out), each text is cut at kPrairieLearnTextBytes.

#include <cstddef>
#include <nlohmann/json.hpp>

#include "grading_result.h"
#include "common/manifest.h"

namespace grader {

constexpr std::size_t kPrairieLearnImageBytes = 600 * 1024;  // of data: URLs, all tests together
constexpr std::size_t kPrairieLearnTextBytes = 16 * 1024;    // per message or output

nlohmann::json prairielearn_results_json(const grading_result& result, const assignment_info& assignment);

}  // namespace grader
