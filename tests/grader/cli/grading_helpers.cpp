#include "grading_helpers.h"

#include <catch2/catch.hpp>
#include <fstream>

#include "common/atomic_file.h"
#include "gradescope_schema.h"
#include "sandbox/landlock.h"
#include "commands/bench.h"
#include "common/temp_dir.h"
#include "sandbox/sandbox.h"

extern char** environ;

namespace grading_test {

const grader::manifest& kit() {
  static const grader::manifest m = grader::load_manifest(GRADER_MANIFEST);
  return m;
}

std::vector<std::string> environment(const std::vector<std::string>& extra) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    if (std::string(*e).rfind("GRADER_SANDBOX=", 0) != 0) env.push_back(*e);
  }
  env.insert(env.end(), extra.begin(), extra.end());
  return env;
}

grader::process_result run_grader(const std::vector<std::string>& args, const std::vector<std::string>& env,
                                  int pass_fd) {
  grader::process_spec spec;
  spec.argv = {GRADER_EXE, "--manifest", GRADER_MANIFEST};
  spec.argv.insert(spec.argv.end(), args.begin(), args.end());
  spec.env = environment(env);
  spec.limits.wall_s = 600;
  spec.limits.capture_bytes = 1 << 20;
  spec.pass_fd = pass_fd;
  return grader::run_process(spec);
}

graded grade(const std::string& assignment, const fs::path& submission, const fs::path& out,
             const std::vector<std::string>& env, const std::vector<std::string>& selection, int pass_fd) {
  graded g;
  g.out = out;
  std::vector<std::string> args = {"grade", assignment, submission.string(), "--out", out.string(), "--jobs", "2"};
  args.insert(args.end(), selection.begin(), selection.end());
  g.run = run_grader(args, env, pass_fd);
  INFO("grader said:\n" << g.run.out << g.run.err);
  REQUIRE(g.run.exited);
  REQUIRE(g.run.exit_code == 0);
  g.results = json::parse(grader::read_file(out / "results.json"));
  const std::vector<std::string> errors = gradescope_schema_errors(g.results);
  for (const std::string& e : errors) UNSCOPED_INFO(e);
  CHECK(errors.empty());
  return g;
}

bool has_tag(const json& test, const std::string& tag) {
  for (const json& t : test["tags"]) {
    if (t == tag) return true;
  }
  return false;
}
bool is_build_test(const json& test) { return test["number"].get<std::string>().rfind("0.", 0) == 0; }

double max_score(const json& results) {
  double max = 0;
  for (const json& t : results["tests"]) max += t["max_score"].get<double>();
  return max;
}

fs::path hostile_submission(const fs::path& dir, const std::string& prologue, const std::string& initializer) {
  const fs::path submission = dir / "submission";
  grader::write_reference_submission(kit(), "a2", submission);
  const std::string reference = grader::read_file(kit().reference("a2", "inside_triangle.cpp"));
  std::ofstream(submission / "inside_triangle.cpp") << prologue << "\n"
                                                    << reference << "\nstatic const int hostile_trigger = [] {\n"
                                                    << initializer << "\n  return 0;\n}();\n";
  return submission;
}

extern const std::vector<std::string> five_a2_tests;
const std::vector<std::string> five_a2_tests = {"--test", "a2-format", "--test", "a2t1-ccw", "--test", "a2t1-cw",
                                                "--test", "a2t2-small", "--test", "a2t3-edges"};

void check_hostile(const std::string& prologue, const std::string& initializer, expect outcome,
                   const std::string& phrase, const std::vector<std::string>& env, int pass_fd) {
  grader::temp_dir dir("grading-test-");
  const fs::path submission = hostile_submission(dir.path(), prologue, initializer);
  const graded g = grade("a2", submission, dir.path() / "out", env, five_a2_tests, pass_fd);
  CHECK(g.results["tests"].size() == five_a2_tests.size() / 2);
  double lost = 0;
  for (const json& t : g.results["tests"]) {
    const std::string name = t["name"];
    const std::string output = t["output"];
    INFO(name << ":\n" << output);
    const bool a2t1 = has_tag(t, "A2T1") && !is_build_test(t);
    if (outcome == expect::full_marks || (!a2t1 && !(is_build_test(t) && outcome == expect::a2t1_does_not_compile))) {
      CHECK(t["status"] == "passed");
      continue;
    }
    CHECK(t["status"] == "failed");
    CHECK(t["score"] == 0);
    lost += t["max_score"].get<double>();
    if (a2t1) CHECK(output.find(phrase) != std::string::npos);
  }
  CHECK(g.results["score"].get<double>() == Approx(max_score(g.results) - lost));
  if (outcome != expect::full_marks) CHECK(lost > 0);
}

extern const std::vector<std::string> rlimits, bare_rlimits;
const std::vector<std::string> rlimits = {"GRADER_SANDBOX=rlimits"};
const std::vector<std::string> bare_rlimits = {"GRADER_SANDBOX=rlimits-no-landlock", "GRADER_ALLOW_UNSAFE_SANDBOX=1"};
bool bubblewrap_works() { return grader::sandbox::instance().mode() == grader::sandbox_mode::bubblewrap; }
bool landlock_works() { return grader::landlock_ruleset::abi() > 0; }

std::string own_inside_test_rasterizer(const std::string& edge_rule) {
  return R"(#include <algorithm>
#include <cmath>
#include "a2.h"
#include "rasterizer.h"
namespace {
struct pt { float x, y; };
float edge(pt a, pt b, pt p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); }
[[maybe_unused]] bool bottom_right(pt a, pt b) { return b.y > a.y || (b.y == a.y && b.x > a.x); }
bool covers(const Eigen::Vector3f* v, pt p) {
  pt a{v[0].x(), v[0].y()}, b{v[1].x(), v[1].y()}, c{v[2].x(), v[2].y()};
  const float area = edge(a, b, c);
  if (!(area != 0.0f)) return false;
  if (area < 0) std::swap(b, c);
  const pt corner[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) {
    const pt from = corner[i], to = corner[(i + 1) % 3];
    const float e = edge(from, to, p);
    )" + edge_rule +
         R"(
  }
  return true;
}
}  // namespace
void rst::rasterizer::rasterize_triangle(const Triangle& t) {
  const pt a{t.v[0].x(), t.v[0].y()}, b{t.v[1].x(), t.v[1].y()}, c{t.v[2].x(), t.v[2].y()};
  auto range = [](float lo, float hi, int size) {
    return std::make_pair(int(std::clamp(std::floor(lo), 0.0f, float(size))),
                          int(std::clamp(std::ceil(hi), 0.0f, float(size))));
  };
  const auto [x0, x1] = range(std::min({a.x, b.x, c.x}), std::max({a.x, b.x, c.x}), width);
  const auto [y0, y1] = range(std::min({a.y, b.y, c.y}), std::max({a.y, b.y, c.y}), height);
  const float area = edge(a, b, c);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const pt p{x + 0.5f, y + 0.5f};
      if (!covers(t.v, p)) continue;
      const float alpha = edge(b, c, p) / area, beta = edge(c, a, p) / area;
      const float depth = alpha * t.v[0].z() + beta * t.v[1].z() + (1 - alpha - beta) * t.v[2].z();
      const int i = get_index(x, y);
      if (depth < depth_buf[i]) {
        depth_buf[i] = depth;
        set_pixel(Eigen::Vector3f(float(x), float(y), depth), t.getColor());
      }
    }
}
)";
}

}  // namespace grading_test
