#include <fmt/format.h>

#include <algorithm>

#include "evaluation/data/call_results.h"
#include "evaluation/evaluation.h"
#include "evaluation/feedback.h"
#include "evaluation/data/geometry.h"
#include "evaluation/metrics/metric.h"
#include "evaluation/metrics/metric_boolean.h"
#include "evaluation/metrics/metric_coverage.h"
#include "evaluation/metrics/metric_image.h"
#include "evaluation/metrics/metric_matrix.h"
#include "evaluation/mistakes.h"
#include "evaluation/data/outputs.h"
#include "evaluation/metrics/shared_edges.h"

namespace grader {

namespace {

using nlohmann::json;

// The triangles a coverage comparison classifies pixels from: the test's own (screen_triangles)
// or those the reference rasterized (a scene).
std::vector<screen_triangle> geometry_of(const json& input, const driver_output& reference) {
  std::vector<screen_triangle> tris;
  std::string error;
  if (input.value("kind", "") == "screen_triangles") {
    parse_triangles(input["triangles"], tris, error);
    return tris;
  }
  return reference.screen_triangles;
}

coverage_map classify_for(const test_spec& t, const std::vector<screen_triangle>& geometry, const image_data& img) {
  const double distance = param(t.metric, "ambiguous_distance", 1e-3);
  coverage_map m = classify(geometry, img.width, img.height, samples_per_pixel(t), distance,
                            param(t.metric, "depth_tie", 1e-5));
  if (t.metric.params.contains("shared_edge_tolerance"))
    m.on_shared_edge = shared_edge_pixels(geometry, img.width, img.height, distance);
  return m;
}

// `map`: the pixel classes of the expected output's geometry (coverage only).
metric_outcome compare(const test_spec& t, const driver_output& yours, const driver_output& expected,
                       const coverage_map* map, bool check_geometry, bool check_depth) {
  const std::string& kind = t.metric.kind;
  if (kind == "matrix" || kind == "values")
    return compare_numbers(t, call_results(yours.doc), call_results(expected.doc));
  if (kind == "boolean") return compare_booleans(t, call_results(yours.doc), call_results(expected.doc));
  if (kind == "throws") return compare_throws(t, call_results(yours.doc), call_results(expected.doc));
  if (kind == "coverage") return compare_coverage(t, *yours.image, *expected.image, *map, check_geometry, check_depth);
  if (kind == "image") return compare_image(t, *yours.image, *expected.image);
  metric_outcome out;
  out.errors = 1;
  out.summary = "the metric \"" + kind + "\" is unknown";
  return out;
}

bool all_black(const image_data& img) {
  return std::all_of(img.color.begin(), img.color.end(), [](float c) { return c <= 0.5f; });
}

// A model that shows nothing (a black picture, every answer false or 0) cannot be told from work
// not done yet: it never names a mistake.
bool empty_output(const driver_output& o) {
  if (o.image) return all_black(*o.image);
  if (!o.doc.contains("results")) return true;
  for (const json& r : o.doc["results"]) {
    if (!r.contains("value")) continue;
    const json& v = r["value"];
    if (!(v == false || v == 0)) return false;
  }
  return true;
}

std::string hint_for_exception(const std::string& what) {
  if (what.find("get_index") != std::string::npos || what.find("get_sample_index") != std::string::npos)
    return "\nThe loops visit a pixel outside the image: clamp the bounding box to [0, width - 1] x [0, height - 1].";
  if (what.find("set_projection") != std::string::npos || what.find("set_model") != std::string::npos)
    return "\nA matrix has a NaN or infinite entry: look for a division by zero (or tan(90 degrees)).";
  return "";
}

std::string nothing_drawn_hint(const test_spec& t) {
  if (t.scene && !t.scene->filled)
    return "Nothing was drawn: every point was clipped away as behind the camera (w >= 0; in this kit w is the "
           "view-space z, negative in front of the camera, with the lecture's last row (0 0 1 0)). Look at your "
           "projection: still the identity (the stub), or a last row (0 0 -1 0) (OpenGL's matrix, or the expected one "
           "times -1).";
  if (nothing_drawn_mistake(t)) return "Nothing was drawn.";  // the mistake's line says why
  return "Nothing was drawn: is the function still the stub? A covered pixel is drawn when its depth is less "
         "than depth_buf[get_index(x, y)], which starts at +inf.";
}

std::string credit_line(const test_spec& t, double fraction) {
  return fmt::format("Credit {:.0f}% of {} point{} (full credit up to {} errors, none from {}).", fraction * 100,
                     t.points, t.points == 1 ? "" : "s", t.metric.full_credit_at, t.metric.zero_credit_at);
}

// The score's lines: the metric's summary and the credit, the pixels that are not finite, and
// the details (of a test not passed, or the notes of one passed).
std::string outcome_lines(const test_spec& t, const metric_outcome& outcome, double fraction, const driver_output& y,
                          const driver_output& e) {
  std::string message = outcome.summary + ".\n" + credit_line(t, fraction) + "\n";
  if (y.image && y.image->non_finite)
    message += fmt::format(
        "  {} pixels have a NaN or infinite colour (the first at ({}, {})): they count as wrong; "
        "look for a division by zero.\n",
        y.image->non_finite, y.image->first_non_finite_x, y.image->first_non_finite_y);
  if (fraction < 1) {
    message += outcome.details;
    if (y.image && all_black(*y.image) && !all_black(*e.image)) message += nothing_drawn_hint(t) + "\n";
  } else if (outcome.details.find("note:") != std::string::npos) {
    message += outcome.details;
  }
  return message;
}

// The output of mistake model i: computed from the reference's output (an output model), or
// read from the reference's run of the model's input (from_reference is then set). A file that
// cannot be read adds a note to message.
std::optional<driver_output> mistake_output(const test_spec& test, const std::vector<mistake_model>& mistakes,
                                            const std::vector<std::filesystem::path>& mistake_outs, size_t i,
                                            const driver_output& e, bool& from_reference, std::string& message) {
  std::optional<driver_output> model;
  if (mistakes[i].input.is_null()) {
    model = output_model(mistakes[i], test, e);
  } else if (i < mistake_outs.size() && !mistake_outs[i].empty()) {
    read_result r = read_output(mistake_outs[i], test, output_files::raw_or_gzip);
    if (r.output && !r.output->threw) model = std::move(r.output);
    // A shipped file that cannot be read (a corrupt .gz) would silently name no mistake.
    if (!r.output)
      message += "note: the grader cannot read its outputs for the mistake " + mistakes[i].id + ": " + r.error + "\n";
    from_reference = true;
  }
  return model;
}

// Whether the test can tell the model's output from the right answer at all.
bool tells_apart(const test_spec& test, const mistake_model& m, const driver_output& model, const driver_output& e,
                 const coverage_map& map) {
  return credit(compare(test, model, e, &map, false, m.in_depth).errors, test.metric) < 1;
}

// The errors of y against model m's output, as the test counts them: a model run by the reference
// is judged by its own geometry (a coverage test classifies its samples again; a boolean test run
// on moved points is uncertain where those points lie on an edge).
double errors_against_model(const test_spec& test, const mistake_model& m, const driver_output& y,
                            const driver_output& model, const coverage_map& map, bool from_reference) {
  const coverage_map model_map = test.metric.kind == "coverage" && from_reference
                                     ? classify_for(test, geometry_of(m.input, model), *model.image)
                                     : coverage_map{};
  test_spec judged = test;
  if (from_reference && test.metric.kind == "boolean") judged.input = m.input;
  return compare(judged, y, model, from_reference ? &model_map : &map, from_reference, m.in_depth).errors;
}

// The mistakes whose models the student's output matches best (within full credit), equally well,
// in the models' order; empty when none does. Of a blank output, the blank models go to `blank`.
std::vector<const mistake_model*> closest_mistakes(const test_spec& test, const driver_output& y, const driver_output& e,
                                     const coverage_map& map, const std::vector<mistake_model>& mistakes,
                                     const std::vector<std::filesystem::path>& mistake_outs, std::string& message,
                                     std::vector<const mistake_model*>& blank) {
  const bool blank_output = empty_output(y) && !empty_output(e);
  double best = 0;
  std::vector<const mistake_model*> named;
  for (size_t i = 0; i < mistakes.size(); ++i) {
    bool from_reference = false;
    const std::optional<driver_output> model =
        mistake_output(test, mistakes, mistake_outs, i, e, from_reference, message);
    if (!model) continue;
    if (empty_output(*model)) {
      if (blank_output) blank.push_back(&mistakes[i]);
      continue;
    }
    // A model that the test cannot tell from the right answer names nothing.
    if (!tells_apart(test, mistakes[i], *model, e, map)) continue;
    const double errors = errors_against_model(test, mistakes[i], y, *model, map, from_reference);
    if (errors > test.metric.full_credit_at || (!named.empty() && errors > best)) continue;
    if (!named.empty() && errors < best) named.clear();
    named.push_back(&mistakes[i]);
    best = errors;
  }
  return named;
}

// A solution that follows a convention the rubric recognises by a model (rubric_file.h): scored
// against that model's output instead, with the share of the points the rubric lets it keep, when
// that gives more than the reference. Returns the feedback's line ("" when no convention helps).
std::string apply_model_conventions(evaluation& ev, const test_spec& test, const driver_output& y,
                                    const driver_output& e, const coverage_map& map,
                                    const std::vector<mistake_model>& mistakes,
                                    const std::vector<std::filesystem::path>& mistake_outs, std::string& message) {
  double best = ev.fraction, best_credit = 0;
  const mistake_model* used = nullptr;
  for (size_t i = 0; i < mistakes.size(); ++i) {
    const auto c = test.model_conventions.find(mistakes[i].id);
    if (c == test.model_conventions.end()) continue;
    bool from_reference = false;
    const std::optional<driver_output> model = mistake_output(test, mistakes, mistake_outs, i, e, from_reference, message);
    if (!model || empty_output(*model) || !tells_apart(test, mistakes[i], *model, e, map)) continue;
    const double against =
        credit(errors_against_model(test, mistakes[i], y, *model, map, from_reference), test.metric);
    if (against * c->second.keeps > best + 1e-12) {
      best = against * c->second.keeps;
      best_credit = against;
      used = &mistakes[i];
    }
  }
  if (!used) return "";
  ev.fraction = best;
  const test_spec::model_convention& c = test.model_conventions.at(used->id);
  const std::string kept = c.keeps >= 1 ? "accepts it in full"
                                        : fmt::format("keeps {:.0f}% of the test's points for it", c.keeps * 100);
  return fmt::format(
      "Scored against {} ({}): credit {:.0f}% against it; this course's rubric {} (conventions in "
      "grader/rubrics/{}.json): {:.0f}% of {} point{}.\n",
      c.title, used->id, best_credit * 100, kept, test.assignment, best * 100, test.points, test.points == 1 ? "" : "s");
}

// The pictures of a test not passed: as text when they are small, else PNG files in image_dir
// (added to ev.images).
std::string pictures(evaluation& ev, const test_spec& test, const image_data& y, const image_data& e,
                     const pixel_report& pixels, const std::vector<screen_triangle>& geometry,
                     const std::filesystem::path& image_dir) {
  std::vector<Eigen::Vector3d> palette;
  for (const screen_triangle& t : geometry) palette.push_back(t.color);
  if (palette.empty()) palette.push_back(Eigen::Vector3d(255, 255, 255));
  if (ascii_sized(e.width, e.height)) return ascii_triple(y, e, pixels, palette);
  if (image_dir.empty()) return "";
  std::string error;
  if (auto triple = write_png_triple(image_dir, test.id, y, e, pixels, error)) {
    ev.images.push_back(*triple);
    return std::string("Pictures: yours, expected, difference (") + legend_png + ").\n";
  }
  return "(the pictures could not be written: " + error + ")\n";
}

// Scores the student's output y against the reference's e, names the closest mistake and adds
// the pictures.
void score(evaluation& ev, const test_spec& test, const driver_output& y, const driver_output& e,
           const std::vector<mistake_model>& mistakes, const std::vector<std::filesystem::path>& mistake_outs,
           const std::filesystem::path& image_dir) {
  const std::vector<screen_triangle> geometry = geometry_of(test.input, e);
  const bool coverage = test.metric.kind == "coverage";
  const coverage_map map = coverage ? classify_for(test, geometry, *e.image) : coverage_map{};
  const metric_outcome outcome = compare(test, y, e, &map, true, true);
  if (outcome.pixels && outcome.pixels->grader_disagreements > std::max(20, map.width * map.height / 200)) {
    ev.fraction = 0;
    ev.message = fmt::format(
        "The grader could not score this test: at {} pixels the reference's image and the geometry of the test "
        "disagree. This is a fault of the grader, not of your code; please tell your instructor.",
        outcome.pixels->grader_disagreements);
    return;
  }
  ev.fraction = credit(outcome.errors, test.metric);
  std::string message = outcome_lines(test, outcome, ev.fraction, y, e);
  if (ev.fraction < 1) {
    std::vector<const mistake_model*> blank;
    std::vector<const mistake_model*> named =
        closest_mistakes(test, y, e, map, mistakes, mistake_outs, message, blank);
    for (const mistake_model* m : blank) ev.blank_mistakes.push_back({m->id, m->description});
    const std::optional<mistake_model> nothing =
        named.empty() && y.image && e.image && all_black(*y.image) && !all_black(*e.image)
            ? nothing_drawn_mistake(test)
            : std::nullopt;
    if (nothing) named.push_back(&*nothing);
    for (const mistake_model* m : named) ev.mistakes.push_back({m->id, m->description});
    if (!named.empty()) {
      ev.mistake = named.front()->id;
      message += mistake_lines(ev.mistakes);
    }
    const std::string convention = apply_model_conventions(ev, test, y, e, map, mistakes, mistake_outs, message);
    message += convention;
  }
  if (ev.fraction < 1 && outcome.pixels && y.image)
    message += pictures(ev, test, *y.image, *e.image, *outcome.pixels, geometry, image_dir);
  ev.message = message;
}

// evaluate without its guard: reads both outputs and scores them, or says why they cannot be.
void read_and_score(evaluation& ev, const test_spec& test, const std::filesystem::path& student_out,
                    const std::filesystem::path& expected_out, const std::vector<mistake_model>& mistakes,
                    const std::vector<std::filesystem::path>& mistake_outs, const std::filesystem::path& image_dir) {
  if (is_build_test(test)) {
    ev.message = "This test is scored from the build (evaluate_build), not from a driver's outputs.";
    return;
  }
  const read_result expected = read_output(expected_out, test, output_files::raw_or_gzip);
  if (!expected.output || expected.output->threw) {
    ev.message = "The grader could not use the reference's outputs for this test (" +
                 (expected.output ? "the reference threw: " + *expected.output->threw : expected.error) +
                 "). This is a fault of the grader, not of your code; please tell your instructor.";
    return;
  }
  const read_result yours = read_output(student_out, test, output_files::raw);
  if (!yours.output) {
    ev.message = "Your program's output cannot be used: " + yours.error + ".";
    return;
  }
  if (yours.output->threw) {
    ev.message = "Your code threw an exception: " + *yours.output->threw + hint_for_exception(*yours.output->threw);
    return;
  }
  score(ev, test, *yours.output, *expected.output, mistakes, mistake_outs, image_dir);
}

}  // namespace

evaluation evaluate_build(const test_spec& test, bool build_ok, const std::string& build_log,
                          const std::vector<std::string>& all_missing) {
  evaluation ev;
  if (!all_missing.empty()) {
    std::string files;
    for (const std::string& f : all_missing) files += (files.empty() ? "" : ", ") + f;
    ev.message = "Your submission holds none of this assignment's task files (" + files +
                 "), so nothing of yours was built: the stubs were graded in their place. Submit the task "
                 "files themselves (a folder or a .zip of them, or one file), with their names unchanged.";
    return ev;
  }
  ev.fraction = build_ok ? 1 : 0;
  ev.message = build_ok ? "Your files compile and link with the kit's build and declarations."
                        : "Your files do not build with the kit (the compiler's messages are below). Keep the "
                          "declarations of the stubs unchanged, and edit only the task files.\n" +
                              build_log;
  return ev;
}

evaluation evaluate(const test_spec& test, const std::filesystem::path& student_out,
                    const std::filesystem::path& expected_out, const std::vector<mistake_model>& mistakes,
                    const std::vector<std::filesystem::path>& mistake_outs, const std::filesystem::path& image_dir) {
  evaluation ev;
  try {
    read_and_score(ev, test, student_out, expected_out, mistakes, mistake_outs, image_dir);
  } catch (const std::exception& ex) {
    ev.fraction = 0;
    ev.mistake.reset();
    ev.message = std::string("The grader failed while comparing this test's outputs (") + ex.what() +
                 "). This is a fault of the grader; please tell your instructor.";
  } catch (...) {
    ev.fraction = 0;
    ev.message = "The grader failed while comparing this test's outputs. Please tell your instructor.";
  }
  return ev;
}

std::string mistake_lines(const std::vector<named_mistake>& mistakes) {
  if (mistakes.empty()) return "";
  if (mistakes.size() == 1) return "Mistake (" + mistakes[0].id + "): " + mistakes[0].description + "\n";
  std::string ids;
  for (size_t i = 0; i < mistakes.size(); ++i)
    ids += (i == 0 ? "" : i + 1 == mistakes.size() ? " or " : ", ") + mistakes[i].id;
  std::string out = "Mistake (" + ids + "): this test cannot tell them apart.\n";
  for (const named_mistake& m : mistakes) out += "  " + m.id + ": " + m.description + "\n";
  return out;
}

}  // namespace grader
