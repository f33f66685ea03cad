// The wall around the student API (docs/students/README.md, "What your code may use"): a task file that
// includes an engine header (the exact core, the pipeline's shading or sampling helpers, the
// scene code, the app) does not compile, in the kit's build and in the grader, and the message
// names the header and says it is not part of the student API.
#include <catch2/catch.hpp>
#include <fstream>
#include <set>

#include "commands/bench.h"
#include "grading_helpers.h"
#include "sandbox/process.h"
#include "common/temp_dir.h"

using namespace grading_test;

namespace {

std::set<std::string> headers_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".h") names.insert(entry.path().filename().string());
  }
  return names;
}

}  // namespace

TEST_CASE("every engine header has a wall header that stops a student's compile and names it", "[student_api]") {
  REQUIRE(kit().student_api_dirs.size() == 2);
  const fs::path course = kit().student_api_dirs[0], wall = kit().student_api_dirs[1];
  const std::set<std::string> walled = headers_in(wall);
  std::set<std::string> engine;
  for (const fs::path& dir : kit().engine_include_dirs) {
    for (const std::string& name : headers_in(dir)) engine.insert(name);
  }
  REQUIRE(engine.size() > 20);
  CHECK(walled == engine);
  for (const std::string& name : headers_in(course)) CHECK(engine.count(name) == 0);  // no name in both

  grader::temp_dir dir("student-api-test-");
  for (const std::string& name : engine) {
    INFO(name);
    const fs::path source = dir.path() / "task.cpp";
    std::ofstream(source) << "#include \"rasterizer.h\"\n#include \"" << name << "\"\n";
    grader::process_spec compile;
    compile.argv = {kit().compiler.string(), "-E", "-I" + course.string(), "-I" + wall.string(), source.string(),
                    "-o", "/dev/null"};
    for (const fs::path& system : kit().system_include_dirs) compile.argv.push_back("-isystem" + system.string());
    compile.env = {"PATH=/usr/bin:/bin"};
    const grader::process_result compiled = grader::run_process(compile);
    CHECK((compiled.exited && compiled.exit_code != 0));
    CHECK(compiled.err.find(name + " is not part of the student API") != std::string::npos);
  }
}

TEST_CASE("a submission whose A2T2 calls the exact core does not compile in the grader, and is told why",
          "[student_api][slow]") {
  grader::temp_dir dir("student-api-grading-");
  const fs::path submission = dir.path() / "submission";
  grader::write_reference_submission(kit(), "a2", submission);
  std::ofstream(submission / "rasterize_triangle.cpp") << R"(#include "a2.h"
#include "barycentric.h"
#include "exact_raster.h"
#include "rasterizer.h"

void rst::rasterizer::rasterize_triangle(const Triangle& t) {
  for_each_covered_pixel(exact_triangle(t.v), width, height, [&](int x, int y) {
    set_pixel(Eigen::Vector3f(x, y, 0.5f), t.getColor());
  });
}
)";
  const graded g = grade("a2", submission, dir.path() / "out", {}, five_a2_tests);
  bool seen = false;
  for (const json& test : g.results["tests"]) {
    const std::string name = test.value("name", "");
    INFO(name);
    if (name.find("A2T2") == std::string::npos) {
      if (!is_build_test(test)) CHECK(test["score"] == test["max_score"]);  // only A2T2 (and the build) lose
      continue;
    }
    seen = true;
    CHECK(test["score"] == 0);
    const std::string output = test.value("output", "");
    CHECK(output.find("exact_raster.h is not part of the student API") != std::string::npos);
    CHECK(output.find("framework/exact/exact_raster.h") != std::string::npos);
  }
  CHECK(seen);
}

// The wall at link level (grader/grading/engine_calls.h): a task file that declares an engine
// function by hand, without its header, and leaves it to the driver's link earns nothing for its
// task, told the name, the engine folder that defines it and that it is not part of the student
// API; the other tasks keep their points.
namespace {

void check_shortcut(const std::string& assignment, const std::string& file, const std::string& source,
                    const std::string& task, const std::vector<std::string>& selection,
                    const std::vector<std::string>& names, const std::string& folder) {
  grader::temp_dir dir("student-api-link-");
  const fs::path submission = dir.path() / "submission";
  grader::write_reference_submission(kit(), assignment, submission);
  std::ofstream(submission / file) << source;
  const graded g = grade(assignment, submission, dir.path() / "out", {}, selection);
  size_t of_task = 0, others = 0;
  for (const json& test : g.results["tests"]) {
    const std::string name = test.value("name", "");
    INFO(name);
    if (is_build_test(test)) continue;
    if (name.find(task) == std::string::npos) {
      ++others;
      CHECK(test["score"] == test["max_score"]);  // the other tasks keep their points
      continue;
    }
    ++of_task;
    CHECK(test["score"] == 0);
    const std::string output = test.value("output", "");
    INFO(output);
    CHECK(output.find("Your " + file + " uses ") != std::string::npos);
    for (const std::string& used : names) CHECK(output.find(used) != std::string::npos);
    CHECK(output.find("(defined in " + folder + "/)") != std::string::npos);
    CHECK(output.find("not part of the student API") != std::string::npos);
  }
  CHECK(of_task > 0);
  CHECK(others > 0);
}

}  // namespace

TEST_CASE("A2T2 as a loop over the exact core's covered pixels, declared by hand, earns nothing",
          "[student_api][slow]") {
  check_shortcut("a2", "rasterize_triangle.cpp", R"(#include <cstdint>

#include "a2.h"
#include "rasterizer.h"

// The exact core's covered pixels (framework/exact/exact_raster.h), declared by hand.
namespace rst {
struct snapped_triangle {
  int64_t x[3], y[3];
};
class exact_triangle {
 public:
  explicit exact_triangle(const Eigen::Vector3f* v);

 private:
  snapped_triangle part_[5];
  int parts = 0;
};
template <class Pixel>
void for_each_covered_pixel(const exact_triangle& t, int width, int height, Pixel&& pixel);
}  // namespace rst

// A type with a name outside this file: a lambda's (or an unnamed namespace's) cannot instantiate
// a template that is declared and not defined.
struct covered_pixel_painter {
  rst::rasterizer* r;
  const Triangle* t;
  void operator()(int x, int y) const { r->set_pixel(Eigen::Vector3f(x, y, 0.5f), t->getColor()); }
};

void rst::rasterizer::rasterize_triangle(const Triangle& t) {
  for_each_covered_pixel(exact_triangle(t.v), width, height, covered_pixel_painter{this, &t});
}
)",
                 "A2T2", five_a2_tests, {"rst::exact_triangle::exact_triangle(Eigen::Matrix<float, 3, 1, 0, 3, 1> const*)"},
                 "framework/exact");
}

TEST_CASE("A2T1 through the exact core's snapped edge functions, declared by hand, earns nothing",
          "[student_api][slow]") {
  check_shortcut("a2", "inside_triangle.cpp", R"(#include <cstdint>
#include <utility>

#include "a2.h"

// The exact core's snapping and edge functions (framework/exact/exact_raster.h), declared by hand.
namespace rst {
struct snapped_triangle {
  int64_t x[3], y[3];
};
namespace exact {
int64_t snap(double pixels);
}
namespace exact_detail {
struct edge {
  int64_t a, b, x0, y0, bias;
  int64_t at(int64_t X, int64_t Y) const;
};
void make_edges(const snapped_triangle& t, edge (&e)[3]);
}  // namespace exact_detail
}  // namespace rst

bool insideTriangle(float x, float y, const Eigen::Vector3f* v) {
  rst::snapped_triangle t;
  for (int k = 0; k < 3; ++k) {
    t.x[k] = rst::exact::snap(v[k].x());
    t.y[k] = rst::exact::snap(v[k].y());
  }
  const int64_t area = (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.x[2] - t.x[0]) * (t.y[1] - t.y[0]);
  if (area == 0) return false;
  if (area < 0) {
    std::swap(t.x[1], t.x[2]);
    std::swap(t.y[1], t.y[2]);
  }
  rst::exact_detail::edge e[3];
  rst::exact_detail::make_edges(t, e);
  for (const rst::exact_detail::edge& k : e) {
    if (k.at(rst::exact::snap(x), rst::exact::snap(y)) < 0) return false;
  }
  return true;
}
)",
                 "A2T1", five_a2_tests,
                 {"rst::exact::snap(double)", "rst::exact_detail::make_edges(rst::snapped_triangle const&, "
                                              "rst::exact_detail::edge (&) [3])"},
                 "framework/exact");
}

TEST_CASE("A3T6 through the pipeline's bilinear sampling, declared by hand, earns nothing", "[student_api][slow]") {
  check_shortcut("a3", "texture_bilinear.cpp", R"(#include "texture.h"

// The pipeline's bilinear lookup (framework/pipeline/texture_sampling.h), declared by hand.
namespace rst {
Eigen::Vector3f sample_bilinear(const Texture& t, float u, float v);
}

Eigen::Vector3f Texture::getColorBilinear(float u, float v) const { return rst::sample_bilinear(*this, u, v); }
)",
                 "A3T6", {"--test", "a3t6-between", "--test", "a3t6-edges", "--test", "a3t3-texels"},
                 {"rst::sample_bilinear(Texture const&, float, float)"}, "framework/pipeline");
}

TEST_CASE("A3T2 through the pipeline's Blinn-Phong, declared by hand, earns nothing", "[student_api][slow]") {
  check_shortcut("a3", "phong_fragment_shader.cpp", R"(#include <vector>

#include "a3.h"

// The pipeline's shading (framework/pipeline/blinn_phong.h, framework/scene/scene.h), declared by hand.
namespace rst {
struct material {
  Eigen::Vector3f ka, kd, ks;
  float shininess;
};
struct view_light {
  Eigen::Vector3f position;
  Eigen::Vector3f intensity;
};
Eigen::Vector3f blinn_phong(const material& m, const Eigen::Vector3f& surface_color,
                            const std::vector<view_light>& lights, const Eigen::Vector3f& point,
                            const Eigen::Vector3f& unit_normal);
}  // namespace rst

Eigen::Vector3f phong_fragment_shader(const fragment_shader_payload& payload) {
  const rst::material m{a3_shading::ka, Eigen::Vector3f(1, 1, 1), a3_shading::ks, a3_shading::p};
  std::vector<rst::view_light> lights;
  for (const a3_shading::light& l : a3_shading::lights) lights.push_back({l.position, l.intensity});
  return rst::blinn_phong(m, payload.color * 255.0f, lights, payload.view_pos, payload.normal.normalized());
}
)",
                 "A3T2", {"--test", "a3t2-sphere-points", "--test", "a3t2-highlights", "--test", "a3t3-texels"},
                 {"rst::blinn_phong("}, "framework/pipeline");
}

TEST_CASE("A1T2 through the scene code's projection matrix, declared by hand, earns nothing", "[student_api][slow]") {
  check_shortcut("a1", "projection_matrix.cpp", R"(#include "a1.h"

// The scene code's camera and projection (framework/scene/scene.h, camera_matrices.h), declared by hand.
namespace rst {
struct camera {
  Eigen::Vector3f eye{0, 0, 5};
  Eigen::Vector3f target{0, 0, 0};
  Eigen::Vector3f up{0, 1, 0};
  float fov_y_degrees = 45;
  float near = 0.1f;
  float far = 50;
};
Eigen::Matrix4f projection_matrix(const camera& c, float aspect_ratio);
}  // namespace rst

Eigen::Matrix4f get_projection_matrix(float eye_fov, float aspect_ratio, float zNear, float zFar) {
  rst::camera c;
  c.fov_y_degrees = eye_fov;
  c.near = zNear;
  c.far = zFar;
  return rst::projection_matrix(c, aspect_ratio);
}
)",
                 "A1T2", {"--test", "a1t2-course", "--test", "a1t2-wide", "--test", "a1-render-20", "--test", "a1t1-20"},
                 {"rst::projection_matrix(rst::camera const&, float)"}, "framework/scene");
}
