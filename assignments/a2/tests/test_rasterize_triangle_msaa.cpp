// A2T3 (bonus): rst::rasterizer::rasterize_triangle_msaa, through draw() with the course's 2 x 2
// grid (samples at offsets 0.25 and 0.75 in x and y) on a 16 x 8 image.
// No sample here is within 0.01 pixel of an edge; a pixel's colour is the average of its four
// samples, compared with a tolerance of 0.01 per channel (0..255).
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "ascii_raster.h"
#include "rasterizer.h"
#include "screen_triangles.h"

using namespace a2_test;

namespace {

constexpr int kWidth = 16, kHeight = 8;
constexpr float kColourTolerance = 0.01f;

bool near(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return (a - b).cwiseAbs().maxCoeff() <= kColourTolerance;
}

// Draws with 2 x 2 samples per pixel; turns an exception into a failure that names the likely cause.
bool draw_msaa(rst::rasterizer& r, const std::vector<screen_triangle>& triangles) {
  r.set_sample_pattern(rst::sample_pattern::grid(2));
  try {
    draw_screen_triangles(r, triangles);
    return true;
  } catch (const std::exception& e) {
    FAIL_CHECK("draw() threw an exception:\n  "
               << e.what()
               << "\n  Is the bounding box clamped to the image, and the sample index in\n"
                  "  0 .. pattern().count() - 1?");
    return false;
  }
}

std::string show(const screen_triangle& t) {
  std::ostringstream out;
  for (int i = 0; i < 3; ++i) out << (i ? ", " : "") << "(" << t.v[i].x() << ", " << t.v[i].y() << ")";
  return out.str();
}

}  // namespace

TEST_CASE("A2T3 edge pixels are blended and interior pixels are full", "[A2T3]") {
  // A white triangle on black: a pixel with k of its 4 samples inside is 255 * k / 4.
  const screen_triangle t{{{1.0f, 1.0f, 0.5f}, {14.2f, 3.4f, 0.5f}, {5.0f, 7.5f, 0.5f}}, {255, 255, 255}};
  // clang-format off
  const raster expected = rows({
      "0000010000000000",
      "0000343200000000",
      "0001444442000000",
      "0003444444421000",
      "0024444444444200",
      "0044444422100000",
      "0332200000000000",
      "0000000000000000",
  });
  // clang-format on
  rst::rasterizer r(kWidth, kHeight);
  if (!draw_msaa(r, {t})) return;
  // Each pixel as the number of covered samples its grey level says ('?' = not a multiple of 255 / 4).
  const raster yours = picture(r, [](const Eigen::Vector3f& c) {
    const float k = std::round(c.x() / 63.75f);
    return k >= 0 && k <= 4 && near(c, Eigen::Vector3f::Constant(63.75f * k)) ? char('0' + int(k)) : '?';
  });
  bool only_full_or_empty = true, anything = false;
  for (const std::string& row : yours)
    for (char c : row) {
      only_full_or_empty &= c == '0' || c == '4';
      anything |= c != '0';
    }
  INFO("Triangle " << show(t) << ", white on black.\n"
                   << "Each pixel shows how many of its 4 samples are inside: k where the\n"
                   << "colour is 255 * k / 4 ('?' = another colour).\n"
                   << side_by_side(yours, expected)
                   << (!anything ? "  Nothing was drawn: is rasterize_triangle_msaa still the stub?\n"
                       : only_full_or_empty
                           ? "  Every pixel is 0 or 4: one test per pixel, no blending. Test each sample\n"
                             "  s at (x + pattern().offsets[s].x(), y + pattern().offsets[s].y()).\n"
                           : ""));
  CHECK(mismatches(yours, expected) == 0);
}

TEST_CASE("A2T3 two triangles sharing an edge leave no dark seam", "[A2T3]") {
  // A rectangle [2, 14] x [1, 7] cut along its diagonal into a red and a green triangle, both at
  // depth 0.5. Every pixel inside is covered by the two together: red + green = 255.
  const screen_triangle red{{{2, 1, 0.5f}, {14, 1, 0.5f}, {14, 7, 0.5f}}, {255, 0, 0}};
  const screen_triangle green{{{2, 1, 0.5f}, {14, 7, 0.5f}, {2, 7, 0.5f}}, {0, 255, 0}};
  // clang-format off
  const raster expected = rows({
      "................",
      "..GGGGGGGGGGmm..",
      "..GGGGGGGGmmRR..",
      "..GGGGGGmmRRRR..",
      "..GGGGmmRRRRRR..",
      "..GGmmRRRRRRRR..",
      "..mmRRRRRRRRRR..",
      "................",
  });
  // clang-format on
  rst::rasterizer r(kWidth, kHeight);
  if (!draw_msaa(r, {red, green})) return;
  int darker = 0;
  const raster yours = picture(r, [&](const Eigen::Vector3f& c) {
    if (near(c, Eigen::Vector3f::Zero())) return '.';
    if (near(c, {255, 0, 0})) return 'R';
    if (near(c, {0, 255, 0})) return 'G';
    if (std::abs(c.x() + c.y() - 255) <= 2 * kColourTolerance && c.z() <= kColourTolerance) return 'm';
    if (c.x() + c.y() < 255 && c.z() <= kColourTolerance) {
      ++darker;
      return 'd';
    }
    return '?';
  });
  INFO(
      "'R' = red, 'G' = green, 'm' = a mix of the two with red + green = 255,\n"
      "'d' = darker than that (red + green < 255), '.' = black, '?' = another colour\n"
      << side_by_side(yours, expected)
      << (mismatches(yours, raster(kHeight, std::string(kWidth, '.'))) == 0
              ? "  Nothing was drawn: is rasterize_triangle_msaa still the stub?\n"
              : "")
      << (darker ? "  Mistake: black edges. Pixels on the shared edge are darker than either\n"
                   "  triangle. Either the colour is scaled by the covered fraction (then the\n"
                   "  second triangle replaces the first one's share instead of adding to it),\n"
                   "  or the samples share one depth (then the second triangle loses the whole\n"
                   "  pixel). Give every sample its own depth and colour:\n"
                   "  sample_depth(x, y, s) and set_sample(x, y, s, t.getColor()).\n"
                 : ""));
  CHECK(mismatches(yours, expected) == 0);
}

TEST_CASE("A2T3 each sample has its own depth when two triangles cross inside a pixel", "[A2T3]") {
  // Two rectangles [1, 15] x [1, 6] (two triangles each) that pass through each other: red's depth
  // grows with x (0.1 + 0.05 x), blue's falls (0.94 - 0.05 x). They cross at x = 8.4, inside the
  // pixel column x = 8: there the left samples (x = 8.25) see red and the right ones (8.75) blue.
  auto rectangle = [](float depth_at_0, float slope, const Eigen::Vector3f& colour) {
    auto v = [&](float x, float y) { return Eigen::Vector3f(x, y, depth_at_0 + slope * x); };
    return std::vector<screen_triangle>{{{v(1, 1), v(15, 1), v(15, 6)}, colour},
                                        {{v(1, 1), v(15, 6), v(1, 6)}, colour}};
  };
  const std::vector<screen_triangle> red = rectangle(0.1f, 0.05f, {255, 0, 0});
  const std::vector<screen_triangle> blue = rectangle(0.94f, -0.05f, {0, 0, 255});
  // clang-format off
  const raster expected = rows({
      "................",
      "................",
      ".RRRRRRRMBBBBBB.",
      ".RRRRRRRMBBBBBB.",
      ".RRRRRRRMBBBBBB.",
      ".RRRRRRRMBBBBBB.",
      ".RRRRRRRMBBBBBB.",
      "................",
  });
  // clang-format on
  auto classify = [](const Eigen::Vector3f& c) {
    if (near(c, Eigen::Vector3f::Zero())) return '.';
    if (near(c, {255, 0, 0})) return 'R';
    if (near(c, {0, 0, 255})) return 'B';
    if (near(c, {127.5f, 0, 127.5f})) return 'M';
    return '?';
  };
  for (bool red_first : {true, false}) {
    std::vector<screen_triangle> triangles = red_first ? red : blue;
    const std::vector<screen_triangle>& second = red_first ? blue : red;
    triangles.insert(triangles.end(), second.begin(), second.end());
    rst::rasterizer r(kWidth, kHeight);
    if (!draw_msaa(r, triangles)) return;
    const raster yours = picture(r, classify);
    bool column_8_mixed = false;  // any pixel of the column where the triangles cross half red, half blue
    for (int y = 1; y < 6; ++y) column_8_mixed |= at(yours, 8, y) == 'M';
    const bool nothing = mismatches(yours, raster(kHeight, std::string(kWidth, '.'))) == 0;
    INFO("Drawn " << (red_first ? "red" : "blue") << " first. 'R' = red, 'B' = blue, 'M' = half red and half "
                  << "blue,\n'.' = black, '?' = another colour\n"
                  << side_by_side(yours, expected)
                  << (nothing ? "  Nothing was drawn: is rasterize_triangle_msaa still the stub?\n" : "")
                  << (!nothing && !column_8_mixed
                          ? "  Mistake: samples sharing one depth. The triangles cross inside column\n"
                            "  x = 8, but none of its pixels is half red, half blue: each sample must\n"
                            "  keep its own depth, sample_depth(x, y, s), and be depth-tested alone.\n"
                          : ""));
    CHECK(mismatches(yours, expected) == 0);
  }
}
