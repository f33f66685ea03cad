// rasterizer::clear: colour to black, depth to +inf, only the buffers asked for.
// Depth is written by drawing, so this uses the reference A2 rasterize_triangle (a2_tasks_reference).
#include <catch2/catch.hpp>
#include <limits>

#include "rasterizer.h"
#include "support/screen_space.h"

namespace {

constexpr int W = 16, H = 16;
const Eigen::Vector3f white(255, 255, 255);
const float kInf = std::numeric_limits<float>::infinity();

// A triangle over pixel (4, 4) at the given depth.
void draw_at_depth(rst::rasterizer& r, float depth) {
  kit_test::draw_screen(r, {{1, 1, depth}, {12, 1, depth}, {1, 12, depth}}, {{0, 1, 2}}, {white, white, white});
}

void draw_nothing(rst::rasterizer& r) { kit_test::draw_screen(r, {}, {}, {}); }

}  // namespace

TEST_CASE("clear resets only the buffers asked for", "[clear][pipeline]") {
  rst::rasterizer r(W, H);
  const int i = r.get_index(4, 4);
  INFO("a new rasterizer starts black with depth +inf");
  CHECK(r.frame_buffer()[i].isZero());
  CHECK(r.depth_buffer()[i] == kInf);
  draw_at_depth(r, 0.25f);
  REQUIRE(r.frame_buffer()[i] == white);
  REQUIRE(r.depth_buffer()[i] == Approx(0.25f));

  SECTION("Color: colour to black, depth kept") {
    r.clear(rst::Buffers::Color);
    for (const auto& c : r.frame_buffer()) CHECK(c.isZero());
    CHECK(r.depth_buffer()[i] == Approx(0.25f));
  }
  SECTION("Depth: depth to +inf (not 0, which would reject everything), colour kept") {
    r.clear(rst::Buffers::Depth);
    for (float d : r.depth_buffer()) CHECK(d == kInf);
    CHECK(r.frame_buffer()[i] == white);
  }
  SECTION("Color | Depth: both") {
    r.clear(rst::Buffers::Color | rst::Buffers::Depth);
    for (const auto& c : r.frame_buffer()) CHECK(c.isZero());
    for (float d : r.depth_buffer()) CHECK(d == kInf);
  }
}

TEST_CASE("clear also resets the per-sample buffers", "[clear][pipeline][msaa]") {
  rst::rasterizer r(W, H);
  r.set_sample_pattern(rst::sample_pattern::grid(2));
  draw_at_depth(r, 0.25f);
  REQUIRE(kit_test::pixel(r, 4, 4) == white);
  SECTION("colour: a resolve after clear(Color) is black, not the old samples") {
    r.clear(rst::Buffers::Color);
    draw_nothing(r);  // draw() resolves the samples into the frame buffer
    CHECK(kit_test::pixel(r, 4, 4).isZero());
  }
  SECTION("depth: after clear(Depth) a farther triangle passes the depth test again") {
    r.clear(rst::Buffers::Color | rst::Buffers::Depth);
    draw_at_depth(r, 0.75f);
    CHECK(kit_test::pixel(r, 4, 4) == white);
  }
}
