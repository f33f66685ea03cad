// The rasterizer's API rejects bad input with errors that say what is wrong.
#include <catch2/catch.hpp>
#include <limits>
#include <stdexcept>

#include "rasterizer.h"
#include "support/screen_space.h"

namespace {
const float kNaN = std::numeric_limits<float>::quiet_NaN();
const Eigen::Vector3f white(255, 255, 255);
}  // namespace

TEST_CASE("load_positions rejects NaN and infinite positions, naming the position", "[rasterizer]") {
  rst::rasterizer r(8, 8);
  CHECK_THROWS_AS(r.load_positions({{0, 0, 0}, {kNaN, 0, 0}}), std::invalid_argument);
  CHECK_THROWS_WITH(r.load_positions({{0, 0, 0}, {1, 1, 1}, {0, std::numeric_limits<float>::infinity(), 0}}),
                    Catch::Contains("position 2") && Catch::Contains("NaN and infinite"));
}

TEST_CASE("load_indices and load_colors reject bad values", "[rasterizer]") {
  rst::rasterizer r(8, 8);
  CHECK_THROWS_WITH(r.load_indices({{0, 1, 2}, {0, -1, 2}}),
                    Catch::Contains("triangle 1") && Catch::Contains("negative"));
  CHECK_THROWS_WITH(r.load_colors({{0, 0, 0}, {0, 256, 0}}), Catch::Contains("colour 1") && Catch::Contains("0..255"));
  CHECK_THROWS_AS(r.load_colors({{kNaN, 0, 0}}), std::invalid_argument);
}

TEST_CASE("draw rejects an index past the loaded vertices, naming the triangle and the vertex", "[rasterizer]") {
  rst::rasterizer r(8, 8);
  const auto pos = r.load_positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const auto ind = r.load_indices({{0, 1, 2}, {0, 1, 3}});
  const auto col = r.load_colors({white, white, white});
  r.set_projection(kit_test::screen_space_projection());
  CHECK_THROWS_AS(r.draw(pos, ind, col, rst::Primitive::Line), std::out_of_range);
  CHECK_THROWS_WITH(r.draw(pos, ind, col, rst::Primitive::Line),
                    Catch::Contains("triangle 1") && Catch::Contains("vertex 3") && Catch::Contains("3 positions"));
  SECTION("fewer colours than positions is caught the same way") {
    const auto few = r.load_colors({white, white});
    const auto first = r.load_indices({{0, 1, 2}});
    CHECK_THROWS_WITH(r.draw(pos, first, few, rst::Primitive::Line), Catch::Contains("2 colours"));
  }
}

TEST_CASE("draw rejects buffer ids it never handed out", "[rasterizer]") {
  rst::rasterizer r(8, 8);
  const auto pos = r.load_positions({{0, 0, 0}});
  const auto ind = r.load_indices({});
  CHECK_THROWS_WITH(r.draw(pos, rst::ind_buf_id{999}, rst::Primitive::Line), Catch::Contains("index buffer"));
  CHECK_THROWS_WITH(r.draw(rst::pos_buf_id{999}, ind, rst::Primitive::Line), Catch::Contains("position buffer"));
}

TEST_CASE("set_model, set_view and set_projection reject non-finite matrices", "[rasterizer]") {
  rst::rasterizer r(8, 8);
  Eigen::Matrix4f bad = Eigen::Matrix4f::Identity();
  bad(1, 2) = kNaN;
  CHECK_THROWS_WITH(r.set_model(bad), Catch::Contains("set_model") && Catch::Contains("NaN"));
  CHECK_THROWS_WITH(r.set_view(bad), Catch::Contains("set_view"));
  CHECK_THROWS_WITH(r.set_projection(bad), Catch::Contains("set_projection"));
}

TEST_CASE("a wireframe triangle much larger than the image is clipped to it", "[rasterizer][line]") {
  // Every line pixel goes through get_index, which throws outside the image: no throw means no
  // pixel outside. Its first edge crosses the image near y = 5, so some pixels must be lit.
  rst::rasterizer r(16, 16);
  REQUIRE_NOTHROW(kit_test::draw_screen(r, {{-100, 4, 0.5f}, {300, 8, 0.5f}, {8, 300, 0.5f}}, {{0, 1, 2}},
                                        {white, white, white}, rst::Primitive::Line));
  int lit = 0;
  for (const auto& c : r.frame_buffer()) lit += !c.isZero();
  INFO(kit_test::ascii(r));
  CHECK(lit > 0);
}
