// The reference A2T3 rasterize_triangle_msaa with the course's 2x2 grid, through draw().
#include <catch2/catch.hpp>

#include "rasterizer.h"
#include "support/screen_space.h"

namespace {

constexpr int N = 16;
const Eigen::Vector3f white(255, 255, 255);

// The square [2, 10.5] x [2, 10.5] in white, as two counter-clockwise triangles sharing the
// diagonal (2, 2)-(10.5, 10.5), with 2x2 samples at offsets 0.25 and 0.75.
rst::rasterizer draw_square(const Eigen::Vector3f& second_colour = white) {
  rst::rasterizer r(N, N);
  r.set_sample_pattern(rst::sample_pattern::grid(2));
  kit_test::draw_screen(
      r, {{2, 2, 0.5f}, {10.5f, 2, 0.5f}, {10.5f, 10.5f, 0.5f}, {2, 10.5f, 0.5f}, {2, 2, 0.5f}, {10.5f, 10.5f, 0.5f}},
      {{0, 1, 2}, {4, 5, 3}}, {white, white, white, second_colour, second_colour, second_colour});
  return r;
}

// Expected coverage of pixel (x, y) by the square: its samples x + 0.25, x + 0.75 are inside when
// < 10.5 and >= 2, so column 10 has half its samples in, columns 2..9 all; the same for rows.
float coverage(int x, int y) {
  auto axis = [](int v) { return v >= 2 && v <= 9 ? 1.0f : v == 10 ? 0.5f : 0.0f; };
  return axis(x) * axis(y);
}

std::string shades(const rst::rasterizer& r) {
  return kit_test::ascii(N, N, [&](int x, int y) {
    const float v = kit_test::pixel(r, x, y).x();
    return v == 0 ? '.' : v >= 254.5f ? '#' : v >= 127 ? '+' : '-';
  });
}

}  // namespace

TEST_CASE("A2T3 reference: edge pixels get the fraction of samples covered", "[a2][reference][msaa]") {
  const rst::rasterizer r = draw_square();
  std::string expected = kit_test::ascii(N, N, [](int x, int y) {
    const float c = coverage(x, y);
    return c == 0 ? '.' : c == 1 ? '#' : c == 0.5f ? '+' : '-';
  });
  INFO("'#' full colour, '+' half, '-' a quarter, '.' black (top row first)\nexpected:\n"
       << expected << "got:\n"
       << shades(r));
  for (int y = 0; y < N; ++y)
    for (int x = 0; x < N; ++x) {
      const Eigen::Vector3f want = white * coverage(x, y);
      INFO("pixel (" << x << ", " << y << "): expected " << kit_test::str(want) << ", got "
                     << kit_test::str(kit_test::pixel(r, x, y)));
      CHECK((kit_test::pixel(r, x, y) - want).norm() <= 1e-3f);
    }
  INFO("an edge pixel between black and white: the average of its 4 samples, 2 of them white");
  CHECK((kit_test::pixel(r, 10, 5) - Eigen::Vector3f(127.5f, 127.5f, 127.5f)).norm() <= 1e-3f);
}

TEST_CASE("A2T3 reference: no dark pixels along an edge shared by two triangles of one colour",
          "[a2][reference][msaa]") {
  // The diagonal crosses pixels (2,2), (3,3), ... whose samples are split between the halves. With
  // per-sample colour and depth every sample is white; the classic "black edge" comes from
  // blending each triangle's coverage into the pixel separately (or a per-pixel depth test).
  const rst::rasterizer r = draw_square();
  int dark = 0;
  for (int y = 2; y <= 9; ++y)
    for (int x = 2; x <= 9; ++x) dark += (kit_test::pixel(r, x, y) - white).norm() > 1e-3f;
  INFO(dark << " interior pixels are darker than the square's colour ('+' or '-' inside the '#' block):\n"
            << shades(r));
  CHECK(dark == 0);
}

TEST_CASE("A2T3 reference: a diagonal pixel blends the two halves' colours by their samples", "[a2][reference][msaa]") {
  // Pixel (5, 5): the diagonal y = x goes through samples (5.25, 5.25) and (5.75, 5.75), which the
  // top-left rule gives to the lower-right half (it is a left edge there); (5.75, 5.25) is below
  // the diagonal too, so the lower-right half owns 3 samples and the upper-left half 1.
  const Eigen::Vector3f red(255, 0, 0);
  const rst::rasterizer r = draw_square(red);
  const Eigen::Vector3f expected = (3 * white + red) / 4;
  INFO("expected " << kit_test::str(expected) << ", got " << kit_test::str(kit_test::pixel(r, 5, 5)));
  CHECK((kit_test::pixel(r, 5, 5) - expected).norm() <= 1e-3f);
}

TEST_CASE("A2T3 reference: the nearer triangle wins per sample", "[a2][reference][msaa]") {
  // A far white square, then a nearer red triangle covering the left half of pixel column 6
  // (samples at x = 6.25 only): column 6 is half red, half white.
  rst::rasterizer r(N, N);
  r.set_sample_pattern(rst::sample_pattern::grid(2));
  const Eigen::Vector3f red(255, 0, 0);
  kit_test::draw_screen(r, {{0, 0, 0.8f}, {16, 0, 0.8f}, {16, 16, 0.8f}, {0, 16, 0.8f}}, {{0, 1, 2}, {0, 2, 3}},
                        {white, white, white, white});
  kit_test::draw_screen(r, {{0, 0, 0.2f}, {6.5f, 0, 0.2f}, {6.5f, 16, 0.2f}, {0, 16, 0.2f}}, {{0, 1, 2}, {0, 2, 3}},
                        {red, red, red, red});
  CHECK((kit_test::pixel(r, 6, 8) - (white + red) / 2).norm() <= 1e-3f);
  CHECK((kit_test::pixel(r, 3, 8) - red).norm() <= 1e-3f);
  CHECK((kit_test::pixel(r, 9, 8) - white).norm() <= 1e-3f);
  SECTION("drawn in the other order, the far square does not cover the red samples") {
    rst::rasterizer s(N, N);
    s.set_sample_pattern(rst::sample_pattern::grid(2));
    kit_test::draw_screen(s, {{0, 0, 0.2f}, {6.5f, 0, 0.2f}, {6.5f, 16, 0.2f}, {0, 16, 0.2f}}, {{0, 1, 2}, {0, 2, 3}},
                          {red, red, red, red});
    kit_test::draw_screen(s, {{0, 0, 0.8f}, {16, 0, 0.8f}, {16, 16, 0.8f}, {0, 16, 0.8f}}, {{0, 1, 2}, {0, 2, 3}},
                          {white, white, white, white});
    CHECK((kit_test::pixel(s, 6, 8) - (white + red) / 2).norm() <= 1e-3f);
    CHECK((kit_test::pixel(s, 3, 8) - red).norm() <= 1e-3f);
  }
}
