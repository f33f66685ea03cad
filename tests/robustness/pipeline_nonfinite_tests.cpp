// NaN or infinite vertices: rejected where they enter, with an error that says what is wrong, and
// nothing drawn, not even the good triangles of the same call. They enter through
// load_positions and the matrices (checked by the framework tests), through finite values that
// overflow float in the vertex stage (a huge scale), and through Triangle's public members, which
// bypass its setters, in draw_screen_triangles.
#include <catch2/catch.hpp>
#include <limits>
#include <stdexcept>

#include "rasterizer.h"
#include "support/screen_space.h"

namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();
const Eigen::Vector3f white(255, 255, 255);

bool nothing_drawn(const rst::rasterizer& r) {
  for (const auto& c : r.frame_buffer())
    if (!c.isZero()) return false;
  for (float d : r.depth_buffer())
    if (d != kInf) return false;
  return true;
}

Triangle screen_triangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
  Triangle t;
  const Eigen::Vector3f v[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    t.setVertex(k, v[k]);
    t.setColor(k, 255, 255, 255);
  }
  return t;
}

}  // namespace

TEST_CASE("non-finite: finite positions that overflow float in the vertex stage are rejected before drawing",
          "[nonfinite]") {
  // Triangle 0 is ordinary; triangle 1 uses a position that a model scale of 1e30 turns into
  // infinity. Correct answer: std::invalid_argument naming triangle 1 and the position, and an
  // untouched image (the good triangle is not drawn either).
  rst::rasterizer r(16, 16);
  r.set_projection(kit_test::screen_space_projection());
  const auto pos = r.load_positions({{-1e-30f, -1e-30f, 0}, {1e-30f, -1e-30f, 0}, {0, 1e-30f, 0}, {1e10f, 0, 0}});
  const auto ind = r.load_indices({{0, 1, 2}, {0, 1, 3}});
  const auto col = r.load_colors({white, white, white, white});
  Eigen::Matrix4f scale = Eigen::Matrix4f::Identity();
  scale.diagonal().head<3>().setConstant(1e30f);
  r.set_model(scale);
  CHECK_THROWS_AS(r.draw(pos, ind, col, rst::Primitive::Triangle), std::invalid_argument);
  CHECK_THROWS_WITH(r.draw(pos, ind, col, rst::Primitive::Triangle),
                    Catch::Contains("triangle 1") && Catch::Contains("position 3") && Catch::Contains("overflow") &&
                        Catch::Contains("nothing was drawn"));
  INFO(kit_test::ascii(r));
  CHECK(nothing_drawn(r));
  SECTION("the same triangles without the overflowing one are drawn") {
    const auto good = r.load_indices({{0, 1, 2}});
    r.draw(pos, good, col, rst::Primitive::Triangle);
    CHECK(!nothing_drawn(r));
  }
  SECTION("a wireframe is rejected the same way") {
    CHECK_THROWS_WITH(r.draw(pos, ind, col, rst::Primitive::Line), Catch::Contains("overflow"));
    CHECK(nothing_drawn(r));
  }
}

TEST_CASE("non-finite: draw_screen_triangles rejects NaN, infinite and w = 0 vertices set behind the setters' back",
          "[nonfinite]") {
  const Triangle good = screen_triangle({1, 1, 0.5f}, {14, 2, 0.5f}, {7, 14, 0.5f});
  struct bad_case {
    const char* what;
    int vertex;
    Eigen::Vector3f position;
    float w;
  };
  for (const bad_case& c : {bad_case{"NaN x", 1, {kNaN, 2, 0.5f}, 1}, bad_case{"infinite y", 2, {7, kInf, 0.5f}, 1},
                            bad_case{"NaN depth", 0, {1, 1, kNaN}, 1}, bad_case{"w = 0", 2, {7, 14, 0.5f}, 0},
                            bad_case{"w = NaN", 0, {1, 1, 0.5f}, kNaN}}) {
    INFO(c.what);
    Triangle bad = good;
    bad.v[c.vertex] = c.position;  // public members: the setter's check is bypassed
    bad.w[c.vertex] = c.w;
    rst::rasterizer r(16, 16);
    CHECK_THROWS_AS(r.draw_screen_triangles({good, bad}), std::invalid_argument);
    CHECK_THROWS_WITH(r.draw_screen_triangles({good, bad}),
                      Catch::Contains("triangle 1") && Catch::Contains("vertex " + std::to_string(c.vertex)));
    CHECK(nothing_drawn(r));
  }
  SECTION("the setters reject the same values") {
    Triangle t;
    CHECK_THROWS_WITH(t.setVertex(1, {kNaN, 2, 0.5f}), Catch::Contains("NaN or infinite"));
    CHECK_THROWS_WITH(t.setW(2, 0), Catch::Contains("w = 0"));
  }
}

TEST_CASE("non-finite: NaN and infinite positions are rejected by load_positions and nothing is drawn", "[nonfinite]") {
  rst::rasterizer r(16, 16);
  for (const Eigen::Vector3f& p :
       {Eigen::Vector3f(kNaN, 0, 0), Eigen::Vector3f(0, -kInf, 0), Eigen::Vector3f(0, 0, kInf)}) {
    CHECK_THROWS_WITH(kit_test::draw_screen(r, {{1, 1, 0.5f}, {14, 2, 0.5f}, p}, {{0, 1, 2}}, {white, white, white}),
                      Catch::Contains("position 2"));
    CHECK(nothing_drawn(r));
  }
}
