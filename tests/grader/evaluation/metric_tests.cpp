// Each metric on hand-made driver outputs: what counts as an error, what does not (tolerances,
// ambiguous pixels, the position allowance), partial credit, the feedback, and bad outputs.
#include <catch2/catch.hpp>
#include <cmath>

#include "evaluation/evaluation.h"
#include "evaluation/data/gzip_file.h"
#include "evaluation/metrics/metric.h"
#include "evaluation/mistakes.h"
#include "support/outputs.h"

using namespace grader_test;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

json matrix_test(json metric) {
  return {{"id", "m"},
          {"name", "A1T1 m"},
          {"tasks", {"A1T1"}},
          {"points", 1},
          {"input", {{"kind", "call"}, {"function", "get_model_matrix"}, {"args", {20}}}},
          {"metric", metric}};
}

json rows(const Eigen::Matrix4d& m) {
  json r = json::array();
  for (int i = 0; i < 4; ++i) r.push_back({m(i, 0), m(i, 1), m(i, 2), m(i, 3)});
  return r;
}

Eigen::Matrix4d rotation(double degrees) {
  const double a = degrees * M_PI / 180;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = m(1, 1) = std::cos(a);
  m(0, 1) = -std::sin(a);
  m(1, 0) = std::sin(a);
  return m;
}

grader::evaluation grade_calls(const grader::test_spec& t, const json& yours, const json& expected,
                               const std::vector<grader::mistake_model>& mistakes = {}) {
  temp_dir dir("calls");
  write_calls(dir.path / "yours", yours);
  write_calls(dir.path / "expected", expected);
  return grader::evaluate(t, dir.path / "yours", dir.path / "expected", mistakes,
                          std::vector<fs::path>(mistakes.size()), dir.path / "images");
}

json value(const json& v) { return json::array({{{"value", v}}}); }

}  // namespace

TEST_CASE("partial credit: full up to full_credit_at, none from zero_credit_at, linear between", "[grader][metric]") {
  grader::metric_spec m;
  m.full_credit_at = 2;
  m.zero_credit_at = 6;
  CHECK(grader::credit(0, m) == 1);
  CHECK(grader::credit(2, m) == 1);
  CHECK(grader::credit(3, m) == Approx(0.75));
  CHECK(grader::credit(5, m) == Approx(0.25));
  CHECK(grader::credit(6, m) == 0);
  CHECK(grader::credit(100, m) == 0);
}

TEST_CASE("matrix: entries within abs + rel tolerance, a wrong entry costs, NaN and exceptions are errors",
          "[grader][metric]") {
  const auto t = spec(matrix_test({{"kind", "matrix"},
                                   {"abs_tolerance", 1e-5},
                                   {"rel_tolerance", 1e-4},
                                   {"full_credit_at", 0},
                                   {"zero_credit_at", 4}}),
                      "a1");
  const Eigen::Matrix4d e = rotation(20);
  CHECK(grade_calls(t, value(rows(e)), value(rows(e))).fraction == 1);

  Eigen::Matrix4d close = e;
  close(0, 0) += 5e-6;      // within abs
  close(0, 1) *= 1 + 5e-5;  // within rel
  CHECK(grade_calls(t, value(rows(close)), value(rows(e))).fraction == 1);

  Eigen::Matrix4d off = e;
  off(1, 0) += 1e-3;
  const auto one = grade_calls(t, value(rows(off)), value(rows(e)));
  CHECK(one.fraction == Approx(0.75));
  CHECK_THAT(one.message, Contains("1 of 16 entries differ") && Contains("*") && Contains("expected"));

  json nan = rows(e);
  nan[2][2] = nullptr;
  const auto n = grade_calls(t, value(nan), value(rows(e)));
  CHECK(n.fraction == Approx(0.75));
  CHECK_THAT(n.message, Contains("NaN"));

  const auto threw = grade_calls(t, json::array({{{"threw", "boom"}}}), value(rows(e)));
  CHECK(threw.fraction == 0);
  CHECK_THAT(threw.message, Contains("your code threw an exception: boom"));

  const auto shape = grade_calls(t, value(json::array({{1, 0}, {0, 1}})), value(rows(e)));
  CHECK(shape.fraction == 0);
  CHECK_THAT(shape.message, Contains("wrong shape"));

  // The reference throws: the student must throw too.
  CHECK(grade_calls(t, json::array({{{"threw", "mine"}}}), json::array({{{"threw", "ref"}}})).fraction == 1);
  CHECK(grade_calls(t, value(rows(e)), json::array({{{"threw", "ref"}}})).fraction == Approx(0.75));
}

TEST_CASE("matrix: a homogeneous scale is accepted only when the test says so, and only a positive one",
          "[grader][metric]") {
  json m = {{"kind", "matrix"}, {"abs_tolerance", 1e-5}, {"rel_tolerance", 1e-4}, {"zero_credit_at", 1}};
  const Eigen::Matrix4d e = rotation(35);
  CHECK(grade_calls(spec(matrix_test(m), "a1"), value(rows(2.5 * e)), value(rows(e))).fraction == 0);
  m["homogeneous_scale"] = true;
  const auto t = spec(matrix_test(m), "a1");
  CHECK(grade_calls(t, value(rows(2.5 * e)), value(rows(e))).fraction == 1);
  CHECK(grade_calls(t, value(rows(-1.0 * e)), value(rows(e))).fraction == 0);
  Eigen::Matrix4d skewed = 2.5 * e;
  skewed(0, 0) *= 1.01;
  CHECK(grade_calls(t, value(rows(skewed)), value(rows(e))).fraction == 0);
}

TEST_CASE("values: numbers, vectors and lists with a tolerance, and a shorter list is wrong", "[grader][metric]") {
  const auto t = spec({{"id", "v"},
                       {"name", "A0T6 v"},
                       {"tasks", {"A0T6"}},
                       {"points", 1},
                       {"input", {{"kind", "call"}, {"function", "convolve_1d"}, {"args", {{1, 2, 3}, {0, 1, 0}}}}},
                       {"metric", {{"kind", "values"}, {"abs_tolerance", 1e-4}, {"zero_credit_at", 3}}}},
                      "a0");
  CHECK(grade_calls(t, value({1, 2, 3.00005}), value({1, 2, 3})).fraction == 1);
  const auto one = grade_calls(t, value({1, 2.1, 3}), value({1, 2, 3}));
  CHECK(one.fraction == Approx(2.0 / 3));
  CHECK_THAT(one.message, Contains("yours:") && Contains("2.1"));
  CHECK(grade_calls(t, value({1, 2}), value({1, 2, 3})).fraction == 0);
}

TEST_CASE("values with error_scale: a value counts by how far beyond the tolerance it is", "[grader][metric]") {
  // An output off by a small constant (A3's ambient added once per light: 12.75 in every channel)
  // keeps most of its points; one far off costs a whole error, as without error_scale.
  const auto t = spec({{"id", "v"},
                       {"name", "A0T6 v"},
                       {"tasks", {"A0T6"}},
                       {"points", 1},
                       {"input", {{"kind", "call"}, {"function", "convolve_1d"}, {"args", {{1, 2, 3}, {0, 1, 0}}}}},
                       {"metric", {{"kind", "values"}, {"abs_tolerance", 2}, {"rel_tolerance", 0}, {"error_scale", 128}, {"zero_credit_at", 3}}}},
                      "a0");
  const auto offset = grade_calls(t, value({112.75, 112.75, 112.75}), value({100, 100, 100}));
  CHECK(offset.fraction == Approx(1 - 3 * (10.75 / 128) / 3));
  CHECK_THAT(offset.message, Contains("errors") && Contains("min(1, d / 128)"));
  CHECK(grade_calls(t, value({100, 100, 400}), value({100, 100, 100})).fraction == Approx(2.0 / 3));
  CHECK(grade_calls(t, value({101, 99, 102}), value({100, 100, 100})).fraction == 1);
}

TEST_CASE("boolean: answers that differ count, points within the ambiguous distance of an edge never do",
          "[grader][metric]") {
  const json tri = {{0, 0, 0}, {8, 0, 0}, {0, 8, 0}};
  const auto t = spec(
      {{"id", "b"},
       {"name", "A2T1 b"},
       {"tasks", {"A2T1"}},
       {"points", 1},
       {"input",
        {{"kind", "call"}, {"function", "insideTriangle"}, {"calls", {{1, 1, tri}, {4, 0.0005, tri}, {9, 9, tri}}}}},
       {"metric", {{"kind", "boolean"}, {"ambiguous_distance", 1e-3}, {"zero_credit_at", 2}}}},
      "a2");
  const json expected = {{{"value", true}}, {{"value", true}}, {{"value", false}}};
  // The second point is 0.0005 from the edge y = 0: either answer is fine.
  CHECK(grade_calls(t, {{{"value", true}}, {{"value", false}}, {{"value", false}}}, expected).fraction == 1);
  const auto wrong = grade_calls(t, {{{"value", false}}, {{"value", true}}, {{"value", true}}}, expected);
  CHECK(wrong.fraction == 0);
  CHECK_THAT(wrong.message,
             Contains("2 of 2 answers differ") && Contains("1 points within 0.001 of an edge not counted"));
  CHECK(grade_calls(t, {{{"value", false}}, {{"value", true}}, {{"value", false}}}, expected).fraction == Approx(0.5));
}

TEST_CASE("throws: the call must throw exactly where the reference throws", "[grader][metric]") {
  const auto t = spec({{"id", "z"},
                       {"name", "A1T3 z"},
                       {"tasks", {"A1T3"}},
                       {"points", 1},
                       {"input", {{"kind", "call"}, {"function", "get_rotation"}, {"args", {{0, 0, 0}, 30}}}},
                       {"metric", {{"kind", "throws"}, {"zero_credit_at", 1}}}},
                      "a1");
  const json ref = json::array({{{"threw", "zero axis"}}});
  CHECK(grade_calls(t, json::array({{{"threw", "my message"}}}), ref).fraction == 1);
  const auto no = grade_calls(t, value(rows(Eigen::Matrix4d::Identity())), ref);
  CHECK(no.fraction == 0);
  CHECK_THAT(no.message, Contains("it must throw") && Contains("zero axis"));
}

namespace {

json screen_test(const json& triangles, int w, int h, json metric = json::object(), int samples = 1) {
  metric["kind"] = "coverage";
  if (!metric.contains("zero_credit_at")) metric["zero_credit_at"] = 10;
  return {{"id", "cov"},
          {"name", samples == 1 ? "A2T2 cov" : "A2T3 cov"},
          {"tasks", {samples == 1 ? "A2T2" : "A2T3"}},
          {"points", 2},
          {"input",
           {{"kind", "screen_triangles"}, {"width", w}, {"height", h}, {"samples", samples}, {"triangles", triangles}}},
          {"metric", metric}};
}

std::vector<grader::screen_triangle> tris_of(const json& triangles) {
  std::vector<grader::screen_triangle> out;
  std::string error;
  grader::parse_triangles(triangles, out, error);
  return out;
}

grader::evaluation grade_images(const grader::test_spec& t, const image& yours, const image& expected,
                                const fs::path& image_dir = {},
                                const std::vector<grader::mistake_model>& mistakes = {}) {
  temp_dir dir("images");
  yours.write(dir.path / "yours");
  expected.write(dir.path / "expected");
  return grader::evaluate(t, dir.path / "yours", dir.path / "expected", mistakes,
                          std::vector<fs::path>(mistakes.size()), image_dir);
}

}  // namespace

TEST_CASE("coverage: missing, extra and wrong-colour pixels are counted apart", "[grader][metric]") {
  const json tris = {{{"v", {{1.2, 1.1, 0.5}, {7.3, 2.2, 0.5}, {3.4, 7.6, 0.5}}}, {"color", {255, 0, 0}}}};
  const auto t = spec(screen_test(tris, 8, 8), "a2");
  const image expected = draw(tris_of(tris), 8, 8);
  CHECK(grade_images(t, expected, expected).fraction == 1);

  image y = expected;
  y.set(3, 3, 0, 0, 0);    // missing
  y.set(0, 7, 255, 0, 0);  // extra
  y.set(4, 4, 0, 255, 0);  // wrong colour
  const auto ev = grade_images(t, y, expected);
  CHECK(ev.fraction == Approx(0.7));
  CHECK_THAT(ev.message, Contains("3 pixels wrong: 1 missing, 1 extra, 1 wrong colour"));
  // The ASCII triple of a tiny image: yours / expected / difference with 'x' and '+'.
  CHECK_THAT(ev.message,
             Contains("yours") && Contains("difference") && Contains("x") && Contains("+") && Contains("!"));
  CHECK(ev.images.empty());

  image faint = expected;
  faint.set(3, 3, 254.5f, 0.4f, 0);  // within the colour threshold of 1
  CHECK(grade_images(t, faint, expected).fraction == 1);

  const auto none = grade_images(t, image(8, 8), expected);
  CHECK(none.fraction == 0);
  CHECK_THAT(none.message, Contains("Nothing was drawn"));
}

TEST_CASE("coverage: pixels whose centre is within the ambiguous distance of an edge never cost points",
          "[grader][metric]") {
  // Vertices on pixel centres: the centres on the two axis-aligned edges are ambiguous.
  const json tris = {{{"v", {{1.5, 1.5, 0.5}, {6.5, 1.5, 0.5}, {1.5, 6.5, 0.5}}}, {"color", {0, 255, 0}}}};
  const auto t = spec(screen_test(tris, 8, 8, {{"ambiguous_distance", 1e-3}}), "a2");
  const image expected = draw(tris_of(tris), 8, 8);
  image y = expected;
  for (int x = 1; x <= 6; ++x) y.set(x, 1, 0, 255, 0);    // the bottom edge drawn (top-left says: not)
  for (int yy = 1; yy <= 6; ++yy) y.set(1, yy, 0, 0, 0);  // the left edge left out (top-left says: drawn)
  const auto ev = grade_images(t, y, expected);
  CHECK(ev.fraction == 1);
  // An unambiguous interior pixel still counts.
  y.set(2, 2, 0, 0, 0);
  const auto miss = grade_images(t, y, expected);
  CHECK(miss.fraction == Approx(0.9));
  CHECK_THAT(miss.message, Contains("1 missing") && Contains("not counted"));
}

TEST_CASE("coverage: depth ties are not counted, and with depth_tolerance the depth buffer must match",
          "[grader][metric]") {
  const json tris = {{{"v", {{0.2, 0.3, 0.5}, {7.8, 0.1, 0.5}, {4.1, 7.7, 0.5}}}, {"color", {255, 0, 0}}},
                     {{"v", {{0.1, 7.6, 0.5}, {7.7, 7.9, 0.5}, {3.9, 0.2, 0.5}}}, {"color", {0, 0, 255}}}};
  const auto tie = spec(screen_test(tris, 8, 8, {{"depth_tie", 1e-5}}), "a2");
  const image expected = draw(tris_of(tris), 8, 8);
  image other = expected;  // where both cover a centre at the same depth, either colour is right
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      if (tris_of(tris)[0].inside(x + 0.5, y + 0.5) && tris_of(tris)[1].inside(x + 0.5, y + 0.5))
        other.set(x, y, 0, 0, 255);
  CHECK(grade_images(tie, other, expected).fraction == 1);

  const json one = {tris[0]};
  const auto depth = spec(screen_test(one, 8, 8, {{"depth_tolerance", 1e-4}}), "a2");
  const image e1 = draw(tris_of(one), 8, 8);
  image y1 = e1;
  y1.depth[y1.index(4, 3)] += 1e-3f;
  y1.depth[y1.index(3, 3)] = NAN;
  const auto ev = grade_images(depth, y1, e1);
  CHECK(ev.fraction == Approx(0.8));
  CHECK_THAT(ev.message, Contains("2 wrong depth"));

  // A NaN colour in a correct picture costs that pixel only.
  image nan = e1;
  nan.color[nan.index(4, 3) * 3 + 1] = NAN;
  const auto n = grade_images(depth, nan, e1);
  CHECK(n.fraction == Approx(0.9));
  CHECK_THAT(n.message, Contains("1 pixels have a NaN or infinite colour (the first at (4, 3))"));
}

TEST_CASE("image: a one-pixel position deviation is allowed, two are not", "[grader][metric]") {
  auto line = [](int w, int h, int row) {
    image img(w, h);
    for (int x = 2; x < w - 2; ++x) img.set(x, row, 255, 255, 255);
    return img;
  };
  const json t = {
      {"id", "wire"},
      {"name", "A1T1 wire"},
      {"tasks", {"A1T1", "A1T2"}},
      {"points", 2},
      {"input",
       {{"kind", "scene"},
        {"scene",
         {{"width", 30},
          {"height", 20},
          {"objects", {{{"triangles", {{"positions", {{0, 0, -1}, {1, 0, -1}, {0, 1, -1}}}}}}}},
          {"effects", {{"wireframe", true}}}}},
        {"angle", 0}}},
      {"metric", {{"kind", "image"}, {"colour_threshold", 8}, {"position_allowance", 1}, {"zero_credit_at", 40}}}};
  const auto s = spec(t, "a1");
  const image expected = line(30, 20, 10);
  CHECK(grade_images(s, line(30, 20, 11), expected).fraction == 1);
  const auto two = grade_images(s, line(30, 20, 12), expected);
  CHECK(two.fraction == 0);
  CHECK_THAT(two.message, Contains("26 missing, 26 extra"));
  const auto none = grade_images(s, image(30, 20), expected);
  CHECK_THAT(none.message, Contains("26 missing") && Contains("Nothing was drawn") && Contains("behind the camera"));
}

TEST_CASE("feedback: a larger image's failure writes the PNG triple", "[grader][metric]") {
  const json tris = {{{"v", {{3.2, 4.1, 0.5}, {60.7, 9.3, 0.5}, {20.1, 40.9, 0.5}}}, {"color", {255, 128, 0}}}};
  const auto t = spec(screen_test(tris, 64, 48, {{"zero_credit_at", 400}}), "a2");
  const image expected = draw(tris_of(tris), 64, 48);
  image y = expected;
  for (int x = 10; x < 20; ++x) y.set(x, 20, 0, 0, 0);
  temp_dir pictures("pictures");
  const auto ev = grade_images(t, y, expected, pictures.path);
  CHECK(ev.fraction < 1);
  REQUIRE(ev.images.size() == 1);
  CHECK(fs::exists(ev.images[0].yours));
  CHECK(fs::exists(ev.images[0].expected));
  CHECK(fs::exists(ev.images[0].difference));
  CHECK(ev.images[0].difference.filename() == "cov_difference.png");
  CHECK_THAT(ev.message, Contains("magenta = missing") && !Contains("y=47"));
}

TEST_CASE("bad outputs fail the test with a message that says what is wrong, and never throw", "[grader][metric]") {
  const json tris = {{{"v", {{1.2, 1.1, 0.5}, {7.3, 2.2, 0.5}, {3.4, 7.6, 0.5}}}, {"color", {255, 0, 0}}}};
  const auto t = spec(screen_test(tris, 8, 8), "a2");
  temp_dir dir("bad");
  draw(tris_of(tris), 8, 8).write(dir.path / "expected");
  auto check = [&](const std::string& what, const std::function<void(const fs::path&)>& make) {
    const fs::path y = dir.path / ("yours_" + std::to_string(std::hash<std::string>()(what)));
    fs::create_directories(y);
    make(y);
    grader::evaluation ev;
    REQUIRE_NOTHROW(ev = grader::evaluate(t, y, dir.path / "expected", {}, {}, {}));
    INFO(ev.message);
    CHECK(ev.fraction == 0);
    CHECK_THAT(ev.message, Contains(what));
  };
  check("no output.json", [](const fs::path&) {});
  check("not valid JSON", [](const fs::path& y) { std::ofstream(y / "output.json") << "{\"kind\": "; });
  check("image size 8 x 8", [](const fs::path& y) { image(4, 4).write(y); });
  check("color.f32 has 12 bytes", [](const fs::path& y) {
    image(8, 8).write(y);
    write_floats(y / "color.f32", {1, 2, 3});
  });
  check("depth.f32 is missing", [](const fs::path& y) {
    image(8, 8).write(y);
    fs::remove(y / "depth.f32");
  });
  check("1 pixels have a NaN or infinite colour (the first at (1, 7))", [](const fs::path& y) {
    image img(8, 8);
    img.color[5] = NAN;
    img.write(y);
  });
  check("clamp the bounding box", [](const fs::path& y) {
    image(8, 8).write(y, {{"threw", "rasterizer::get_index: pixel (8, 3) is outside the 8x8 image"}});
  });

  const auto calls = spec(matrix_test({{"kind", "matrix"}, {"zero_credit_at", 1}}), "a1");
  write_calls(dir.path / "expected_calls", value(rows(rotation(20))));
  write_calls(dir.path / "yours_calls", json::array());
  const auto ev = grader::evaluate(calls, dir.path / "yours_calls", dir.path / "expected_calls", {}, {}, {});
  CHECK(ev.fraction == 0);
  CHECK_THAT(ev.message, Contains("does not hold the 1 results"));

  // A missing reference output is the grader's fault, and says so.
  const auto ref = grader::evaluate(calls, dir.path / "expected_calls", dir.path / "nowhere", {}, {}, {});
  CHECK(ref.fraction == 0);
  CHECK_THAT(ref.message, Contains("fault of the grader"));
}

TEST_CASE("the expected outputs' float buffers may be gzip files (the student kit's), a driver's may not",
          "[grader][metric]") {
  const json tris = {{{"v", {{1.2, 1.1, 0.5}, {7.3, 2.2, 0.5}, {3.4, 7.6, 0.5}}}, {"color", {255, 0, 0}}}};
  const auto t = spec(screen_test(tris, 8, 8), "a2");
  temp_dir dir("gzip_outputs");
  const fs::path expected = dir.path / "expected", yours = dir.path / "yours", model = dir.path / "model";
  const auto compress = [](const fs::path& file) {
    grader::write_gzip_copy(file, grader::gzip_name(file));
    fs::remove(file);
  };
  draw(tris_of(tris), 8, 8).write(expected);
  draw(tris_of(tris), 8, 8).write(yours);
  compress(expected / "color.f32");
  compress(expected / "depth.f32");
  CHECK(grader::evaluate(t, yours, expected, {}, {}, {}).fraction == 1);

  // Whatever student code leaves in the driver's folder, color.f32.gz is not its color.f32.
  compress(yours / "color.f32");
  grader::evaluation ev = grader::evaluate(t, yours, expected, {}, {}, {});
  CHECK(ev.fraction == 0);
  CHECK_THAT(ev.message, Contains("color.f32 is missing"));

  // A corrupt expected buffer is the grader's fault, and names the file; a mistake model's is noted.
  image(8, 8).write(yours);
  image(8, 8).write(model);
  std::ofstream(grader::gzip_name(model / "depth.f32")) << "not gzip";
  fs::remove(model / "depth.f32");
  const grader::mistake_model mistake{"m", "a mistake", json{{"kind", "screen_triangles"}}};
  ev = grader::evaluate(t, yours, expected, {mistake}, {model}, {});
  CHECK(ev.fraction == 0);
  CHECK_THAT(ev.message, Contains("note: the grader cannot read its outputs for the mistake m: the output file " +
                                  (model / "depth.f32.gz").string() + " is not a valid gzip file"));
  std::ofstream(expected / "depth.f32.gz") << "not gzip";
  ev = grader::evaluate(t, yours, expected, {}, {}, {});
  CHECK(ev.fraction == 0);
  const std::string named = "the output file " + (expected / "depth.f32.gz").string() + " is not a valid gzip file";
  CHECK_THAT(ev.message, Contains("fault of the grader") && Contains(named));
}

TEST_CASE("build tests are scored from the build", "[grader][metric]") {
  const auto t = spec({{"id", "fmt"},
                       {"name", "Submission format"},
                       {"tasks", {"A2T1", "A2T2", "A2T3"}},
                       {"points", 5},
                       {"input", {{"kind", "build"}}},
                       {"metric", {{"kind", "build"}}}},
                      "a2");
  CHECK(grader::is_build_test(t));
  CHECK(t.rubric == "format");
  CHECK(grader::evaluate_build(t, true, "").fraction == 1);
  const auto failed = grader::evaluate_build(t, false, "inside_triangle.cpp:3: error: expected ';'");
  CHECK(failed.fraction == 0);
  CHECK_THAT(failed.message, Contains("expected ';'"));
  CHECK(grader::evaluate(t, "", "", {}, {}, {}).fraction == 0);
  // No task file submitted (the stubs stood in for all): no format points.
  const auto nothing =
      grader::evaluate_build(t, true, "", {"inside_triangle.cpp", "rasterize_triangle.cpp", "rasterize_triangle_msaa.cpp"});
  CHECK(nothing.fraction == 0);
  CHECK_THAT(nothing.message, Contains("none of this assignment's task files") && Contains("inside_triangle.cpp"));
}

TEST_CASE("output-only mistake models: positive n and f, black edges", "[grader][metric][mistakes]") {
  // The projection with positive n, f.
  const json proj = {
      {"id", "p"},
      {"name", "A1T2 p"},
      {"tasks", {"A1T2"}},
      {"points", 1},
      {"input", {{"kind", "call"}, {"function", "get_projection_matrix"}, {"args", {45, 1, 0.1, 50}}}},
      {"metric", {{"kind", "matrix"}, {"abs_tolerance", 1e-5}, {"rel_tolerance", 1e-4}, {"zero_credit_at", 1}}}};
  const auto t = spec(proj, "a1");
  const auto mistakes = grader::mistakes_for(t);
  const Eigen::Matrix4d right = grader::lecture_projection(45, 1, -0.1, -50, false);
  const Eigen::Matrix4d wrong = grader::lecture_projection(45, 1, 0.1, 50, false);
  CHECK(right(3, 2) == 1);
  CHECK(right(0, 0) == Approx(-1 / std::tan(M_PI / 8)));
  const auto ev = grade_calls(t, value(rows(wrong)), value(rows(right)), mistakes);
  CHECK(ev.fraction == 0);
  REQUIRE(ev.mistake);
  CHECK(*ev.mistake == "positive_near_far");
  CHECK_THAT(ev.message, Contains("n = -zNear"));
  const Eigen::Matrix4d fov_radians = grader::lecture_projection(45, 1, -0.1, -50, true);
  const auto rad = grade_calls(t, value(rows(fov_radians)), value(rows(right)), mistakes);
  CHECK(rad.mistake.value_or("") == "degrees_as_radians");
  CHECK_THAT(rad.message, Contains("eye_fov taken as radians"));
  // A wrong matrix that is not the model names nothing.
  Eigen::Matrix4d other = right;
  other(2, 3) = 7;
  CHECK_FALSE(grade_calls(t, value(rows(other)), value(rows(right)), mistakes).mistake);

  // Black edges on two triangles sharing an edge, 2 x 2 samples.
  const json quad = {{{"v", {{1.3, 1.4, 0.5}, {14.6, 2.2, 0.5}, {13.7, 10.6, 0.5}}}, {"color", {250, 140, 40}}},
                     {{"v", {{1.3, 1.4, 0.5}, {13.7, 10.6, 0.5}, {2.1, 9.3, 0.5}}}, {"color", {40, 140, 250}}}};
  const auto ms = spec(screen_test(quad, 16, 12, {{"zero_credit_at", 20}}, 4), "a2");
  const auto geometry = grader::classify(tris_of(quad), 16, 12, 4, 1e-3, 1e-5);
  image expected(16, 12);
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 16; ++x) {
      const Eigen::Vector3f c = geometry.color[geometry.at(x, y)];
      expected.set(x, y, c.x(), c.y(), c.z());
    }
  const grader::image_data black = grader::one_depth_per_pixel_image(tris_of(quad), 16, 12, 4);
  image yours(16, 12);
  yours.color = black.color;
  const auto ms_mistakes = grader::mistakes_for(ms);
  const auto be = grade_images(ms, yours, expected, {}, ms_mistakes);
  CHECK(be.fraction < 1);
  REQUIRE(be.mistake);
  CHECK(*be.mistake == "msaa_black_edges");
  CHECK_THAT(be.message, Contains("sample_depth"));
}
