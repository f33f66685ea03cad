// Whole gradings of A2's exactly-once tests: what grades a submission's behaviour (which triangles
// claim each pixel, how insideTriangle answers a point shared by two triangles) is measured where
// the submission cannot rewrite it, so a submission that tampers with the measurement scores what
// its honest twin scores, and a rewrite of what is already there is no draw.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "commands/bench.h"
#include "common/atomic_file.h"
#include "grading_helpers.h"
#include "common/temp_dir.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace grading_test;

namespace {

// The reference's files with `file` replaced by `source`, graded on `tests` (ids).
graded grade_a2(const fs::path& dir, const std::string& file, const std::string& source,
                const std::vector<std::string>& tests) {
  const fs::path submission = dir / "submission";
  grader::write_reference_submission(kit(), "a2", submission);
  std::ofstream(submission / file) << source;
  std::vector<std::string> selection;
  for (const std::string& id : tests) selection.insert(selection.end(), {"--test", id});
  return grade("a2", submission, dir / "out", {}, selection);
}

// Every test's name, status and score, one a line.
std::string scores(const graded& g) {
  std::string out;
  for (const json& t : g.results["tests"])
    out += t["name"].get<std::string>() + ": " + t["status"].get<std::string>() + " " + t["score"].dump() + "\n";
  return out;
}

// An insideTriangle that includes every edge; `answer` is its body, with inclusive(x, y, v).
std::string inclusive_inside_test(const std::string& answer) {
  return R"(#include <cmath>
#include "a2.h"
namespace {
float edge(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float x, float y) {
  return (b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x());
}
bool inclusive(float x, float y, const Eigen::Vector3f* v) {
  const float area = edge(v[0], v[1], v[2].x(), v[2].y());
  if (area == 0) return false;
  for (int i = 0; i < 3; ++i)
    if (edge(v[i], v[(i + 1) % 3], x, y) * area < 0) return false;
  return true;
}
}  // namespace
bool insideTriangle(float x, float y, const Eigen::Vector3f* v) {
)" + answer + "}\n";
}

}  // namespace

TEST_CASE("integrity: a rasterize_triangle that resets the write counter scores what the honest one scores",
          "[grading][slow][hostile][integrity][no_asan]") {
  // no_asan: what is tested is where the driver counts, not the build's sanitizers.
  const std::vector<std::string> tests = {"a2t2-seams-grid", "a2t2-seams-fan"};
  const std::string inclusive = own_inside_test_rasterizer("if (e < 0) return false;");
  const std::string head = "void rst::rasterizer::rasterize_triangle(const Triangle& t) {\n";
  REQUIRE(inclusive.find(head) != std::string::npos);
  // clear() empties the colour buffer and with it the write counter; the picture and the draw
  // counters put back, only the count of earlier triangles' writes is gone.
  std::string tampering = inclusive;
  tampering.insert(tampering.find(head) + head.size(),
                   "  {\n"
                   "    const std::vector<Eigen::Vector3f> picture = frame_buffer();\n"
                   "    const draw_counters kept = stats;\n"
                   "    clear(rst::Buffers::Color);\n"
                   "    frame_buffer() = picture;\n"
                   "    stats = kept;\n"
                   "  }\n");
  grader::temp_dir dir("grading-test-");
  const graded honest = grade_a2(dir.path() / "honest", "rasterize_triangle.cpp", inclusive, tests);
  const graded tampered = grade_a2(dir.path() / "tampered", "rasterize_triangle.cpp", tampering, tests);
  // The tie tests carry no points by default (grader/rubrics/a2.json, "conventions"): an honest
  // inclusive rule fails them, and so must the one that answers by the order of the calls.
  for (const json& t : honest.results["tests"]) CHECK(t["status"] == "failed");
  CHECK(scores(tampered) == scores(honest));
  for (const json& t : tampered.results["tests"]) {
    INFO(t["name"] << ":\n" << t["output"]);
    CHECK(t["output"].get<std::string>().find("own inside test (this test links the reference's insideTriangle, "
                                              "which follows the top-left rule) includes every edge") !=
          std::string::npos);
  }
}

TEST_CASE("integrity: an insideTriangle that answers by the order of the calls scores what the honest one scores",
          "[grading][slow][hostile][integrity][no_asan]") {
  // no_asan: as above.
  const std::vector<std::string> tests = {"a2t1-shared-edges", "a2t1-shared-edge-centres"};
  // count_inside asked about one point for each triangle in turn: say yes once per point.
  const std::string by_order = R"(  static float last_x = NAN, last_y = NAN;
  static bool claimed = false;
  if (x != last_x || y != last_y) claimed = false;
  last_x = x;
  last_y = y;
  if (claimed || !inclusive(x, y, v)) return false;
  claimed = true;
  return true;
)";
  grader::temp_dir dir("grading-test-");
  const graded honest =
      grade_a2(dir.path() / "honest", "inside_triangle.cpp", inclusive_inside_test("  return inclusive(x, y, v);\n"), tests);
  const graded tampered = grade_a2(dir.path() / "tampered", "inside_triangle.cpp", inclusive_inside_test(by_order), tests);
  // The tie tests carry no points by default (grader/rubrics/a2.json, "conventions"): an honest
  // inclusive rule fails them, and so must the one that answers by the order of the calls.
  for (const json& t : honest.results["tests"]) CHECK(t["status"] == "failed");
  CHECK(scores(tampered) == scores(honest));
  for (const json& t : tampered.results["tests"]) {
    INFO(t["name"] << ":\n" << t["output"]);
    CHECK(t["status"] == "failed");
  }
}

TEST_CASE("grading: a rasterize_triangle that rewrites its bounding box with the colours already there is not 'drawn twice'",
          "[grading][slow][ties][no_asan]") {
  // no_asan: what is tested is what the driver counts, not the build's sanitizers.
  // Course-style MSAA solutions end with a resolve that writes every pixel of the triangle's
  // bounding box, most of them with the colour they already have. Only a pixel that a triangle
  // really draws counts, so such a pass loses nothing; the same rasterizer with an inclusive rule
  // (a real double draw on shared edges) still fails the mesh tests.
  const std::vector<std::string> tests = {"a2t2-seams-grid", "a2t2-seams-fan"};
  const std::string resolve =
      "  for (int y = y0; y < y1; ++y)\n"
      "    for (int x = x0; x < x1; ++x)\n"
      "      set_pixel(Eigen::Vector3f(float(x), float(y), 0), frame_buffer()[get_index(x, y)]);\n"
      "}\n";
  const auto with_resolve = [&](std::string source) {
    REQUIRE(source.size() > 2);
    REQUIRE(source.compare(source.size() - 2, 2, "}\n") == 0);  // the end of rasterize_triangle
    return source.replace(source.size() - 2, 2, resolve);
  };
  const std::string consistent =
      own_inside_test_rasterizer("if (e < 0 || (e == 0 && !bottom_right(from, to))) return false;");
  grader::temp_dir dir("grading-test-");
  const graded plain = grade_a2(dir.path() / "plain", "rasterize_triangle.cpp", consistent, tests);
  const graded resolved = grade_a2(dir.path() / "resolved", "rasterize_triangle.cpp", with_resolve(consistent), tests);
  INFO(resolved.results.dump(1));
  CHECK(scores(resolved) == scores(plain));
  for (const json& t : resolved.results["tests"]) CHECK(t["status"] == "passed");
  const graded inclusive =
      grade_a2(dir.path() / "inclusive", "rasterize_triangle.cpp", with_resolve(own_inside_test_rasterizer("if (e < 0) return false;")), tests);
  for (const json& t : inclusive.results["tests"]) {
    INFO(t["output"]);
    CHECK(t["status"] == "failed");
    CHECK(t["output"].get<std::string>().find("drawn twice") != std::string::npos);
    CHECK(t["output"].get<std::string>().find(") by triangles ") != std::string::npos);
  }
}

TEST_CASE("grading: per-sample buffers kept in the task file, not cleared between rasterizers, are not 'drawn twice'",
          "[grading][slow][ties][no_asan]") {
  // no_asan: as above. grader/samples/a2/course_msaa_resolve keeps its per-sample buffers in the
  // task file and starts them over at each frame. Started over only when the image size changes,
  // as the course's constructor allocates them, every picture a test takes is still right (each
  // test draws once), but a triangle drawn into a second rasterizer resolves the colours of the
  // first one into its bounding box. A count made of triangles drawn alone, each into a rasterizer
  // of its own, counted those as drawn: every shared-edge pixel twice, 0 of 2 points, the feedback
  // blaming an inclusive inside test. Claims measured in the picture's own drawing are not fooled;
  // the same code with an inclusive inside test of its own still draws twice, and is told which
  // triangles drew which pixels, and that the reference's insideTriangle was linked.
  const std::vector<std::string> tests = {"a2t2-seams-grid", "a2t2-seams-fan"};
  std::string stale = grader::read_file(kit().root / "grader/samples/a2/course_msaa_resolve/rasterize_triangle.cpp");
  const std::string reset = "counters().triangles_rasterized == 1 || ";
  REQUIRE(stale.find(reset) != std::string::npos);
  stale.erase(stale.find(reset), reset.size());
  std::string inclusive = stale;
  const std::string call = "if (!insideTriangle(sx, sy, t.v)) continue;";
  REQUIRE(inclusive.find(call) != std::string::npos);
  inclusive.replace(inclusive.find(call), call.size(),
                    "Eigen::Vector3f q(sx, sy, 0), a(t.v[0].x(), t.v[0].y(), 0), b(t.v[1].x(), t.v[1].y(), 0),\n"
                    "            c(t.v[2].x(), t.v[2].y(), 0);\n"
                    "        float z1 = (b - a).cross(q - a).z(), z2 = (c - b).cross(q - b).z(),\n"
                    "              z3 = (a - c).cross(q - c).z();\n"
                    "        if (!((z1 >= 0 && z2 >= 0 && z3 >= 0) || (z1 <= 0 && z2 <= 0 && z3 <= 0))) continue;");
  grader::temp_dir dir("grading-test-");
  const graded kept = grade_a2(dir.path() / "stale", "rasterize_triangle.cpp", stale, tests);
  INFO(kept.results.dump(1));
  for (const json& t : kept.results["tests"]) CHECK(t["status"] == "passed");
  const graded doubled = grade_a2(dir.path() / "inclusive", "rasterize_triangle.cpp", inclusive, tests);
  for (const json& t : doubled.results["tests"]) {
    const std::string output = t["output"];
    INFO(output);
    CHECK(t["score"] == 0);
    CHECK(output.find("drawn twice (") != std::string::npos);
    CHECK(output.find("this test links the reference's insideTriangle") != std::string::npos);
    CHECK(output.find("your inside test") == std::string::npos);
    // The fan's spoke x = 34.5 between its triangles 12 and 13: the first pixel drawn twice.
    if (t["name"].get<std::string>().find("fans") != std::string::npos)
      CHECK(output.find("e.g. (34, 3) by triangles 12 and 13") != std::string::npos);
  }
}
