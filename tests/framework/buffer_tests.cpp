// The rasterizer's buffers: get_index at every border, set_pixel, per-sample storage.
#include <catch2/catch.hpp>
#include <stdexcept>

#include "rasterizer.h"
#include "support/screen_space.h"

namespace {
constexpr int W = 7, H = 5;  // not square, so swapped width and height show
}

TEST_CASE("get_index: row 0 of the buffer is the top of the image", "[buffer]") {
  // index = (height - 1 - y) * width + x, pixel (x, y) with +y up.
  rst::rasterizer r(W, H);
  CHECK(r.get_index(0, H - 1) == 0);          // top-left
  CHECK(r.get_index(W - 1, H - 1) == W - 1);  // top-right
  CHECK(r.get_index(0, 0) == (H - 1) * W);    // bottom-left
  CHECK(r.get_index(W - 1, 0) == W * H - 1);  // bottom-right: the last element, not past it
  CHECK(r.get_index(3, 2) == (H - 1 - 2) * W + 3);
  INFO("the course skeleton's (height - y) * width + x gives " << H * W << " at (0, 0): one row past the end");
  CHECK(r.get_index(0, 0) < W * H);
}

TEST_CASE("get_index throws std::out_of_range naming the pixel outside the image", "[buffer]") {
  rst::rasterizer r(W, H);
  CHECK_THROWS_AS(r.get_index(-1, 0), std::out_of_range);
  CHECK_THROWS_AS(r.get_index(W, 0), std::out_of_range);
  CHECK_THROWS_AS(r.get_index(0, -1), std::out_of_range);
  CHECK_THROWS_AS(r.get_index(0, H), std::out_of_range);
  CHECK_THROWS_AS(r.get_index(W, H), std::out_of_range);
  CHECK_THROWS_WITH(r.get_index(W, 2), Catch::Contains("(7, 2)") && Catch::Contains("7x5"));
}

TEST_CASE("set_pixel writes inside the image and ignores points outside", "[buffer]") {
  rst::rasterizer r(W, H);
  const Eigen::Vector3f red(255, 0, 0);
  SECTION("outside: nothing changes, nothing throws") {
    for (const Eigen::Vector3f& p :
         {Eigen::Vector3f(-1, 0, 0), Eigen::Vector3f(-0.5f, 2, 0), Eigen::Vector3f(W, 0, 0), Eigen::Vector3f(0, H, 0),
          Eigen::Vector3f(0, -0.25f, 0), Eigen::Vector3f(1e9f, 1e9f, 0)}) {
      INFO("set_pixel at (" << p.transpose() << ")");
      REQUIRE_NOTHROW(r.set_pixel(p, red));
    }
    for (const auto& c : r.frame_buffer()) CHECK(c.isZero());
  }
  SECTION("inside: (x, y) writes the pixel that contains it") {
    r.set_pixel({W - 0.5f, H - 0.5f, 0}, red);  // pixel (W-1, H-1): the top-right, index W-1
    CHECK(r.frame_buffer()[W - 1] == red);
    r.set_pixel({0.9f, 0.1f, 0}, red);  // pixel (0, 0): bottom-left
    CHECK(r.frame_buffer()[(H - 1) * W] == red);
    int written = 0;
    for (const auto& c : r.frame_buffer()) written += !c.isZero();
    CHECK(written == 2);
  }
}

TEST_CASE("per-sample storage is allocated only for patterns with more than one sample", "[buffer][msaa]") {
  // One colour (3 floats) and one depth (1 float) per pixel; per sample the same again.
  const size_t per_pixel = 3 * sizeof(float) + sizeof(float);
  rst::rasterizer r(W, H);
  INFO("at one sample per pixel there must be no sample buffers (design: no sample buffers at 1 sample)");
  CHECK(r.buffer_bytes() == W * H * per_pixel);
  r.set_sample_pattern(rst::sample_pattern::grid(2));
  CHECK(r.buffer_bytes() == W * H * per_pixel * (1 + 4));
  r.set_sample_pattern(rst::sample_pattern::center());
  CHECK(r.buffer_bytes() == W * H * per_pixel);
  CHECK_THROWS_AS(r.set_sample_pattern(rst::sample_pattern{"empty", {}}), std::invalid_argument);
}

TEST_CASE("get_sample_index: per pixel, then per sample", "[buffer][msaa]") {
  rst::rasterizer r(W, H);
  CHECK_THROWS_AS(r.get_sample_index(0, 0, 0), std::logic_error);  // no sample buffer at 1 sample
  r.set_sample_pattern(rst::sample_pattern::grid(2));
  CHECK(r.get_sample_index(0, H - 1, 0) == 0);
  CHECK(r.get_sample_index(0, H - 1, 3) == 3);
  CHECK(r.get_sample_index(1, H - 1, 0) == 4);
  CHECK(r.get_sample_index(W - 1, 0, 3) == W * H * 4 - 1);
  CHECK_THROWS_AS(r.get_sample_index(0, 0, 4), std::out_of_range);
  CHECK_THROWS_AS(r.get_sample_index(0, 0, -1), std::out_of_range);
  CHECK_THROWS_AS(r.get_sample_index(W, 0, 0), std::out_of_range);
}

TEST_CASE("the rasterizer rejects image sizes it cannot hold", "[buffer]") {
  CHECK_THROWS_AS(rst::rasterizer(0, 10), std::invalid_argument);
  CHECK_THROWS_AS(rst::rasterizer(10, -1), std::invalid_argument);
  CHECK_THROWS_AS(rst::rasterizer(20000, 10), std::invalid_argument);
}
