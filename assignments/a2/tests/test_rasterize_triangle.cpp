// A2T2: rst::rasterizer::rasterize_triangle, through draw() with screen-space triangles
// (screen_triangles.h) on a 16 x 8 image, one sample per pixel at its centre.
// Coverage is compared exactly: every triangle here keeps its edges at least 0.01 pixel away from
// every pixel centre, so no pixel is ambiguous. Depth: 1e-5. Colour: 1e-3.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "ascii_raster.h"
#include "barycentric.h"
#include "rasterizer.h"
#include "screen_triangles.h"

using namespace a2_test;

namespace {

constexpr int kWidth = 16, kHeight = 8;

// Draws, and turns an exception into a failure that names the likely cause.
bool draw_without_exception(rst::rasterizer& r, const std::vector<screen_triangle>& triangles) {
  try {
    draw_screen_triangles(r, triangles);
    return true;
  } catch (const std::exception& e) {
    FAIL_CHECK("draw() threw an exception:\n  "
               << e.what()
               << "\n  Mistake: bounding box not clamped to the image. Clamp it to\n"
                  "  [0, width - 1] x [0, height - 1] before the loops: get_index throws for a\n"
                  "  pixel outside the image (and a raw index would write out of bounds).");
    return false;
  }
}

// Names the classic mistakes by comparing the picture with known wrong pictures.
std::string diagnose_coverage(const raster& yours, const raster& expected, const raster* sampled_at_corners) {
  if (mismatches(yours, raster(yours.size(), std::string(yours[0].size(), '.'))) == 0)
    return "  Nothing was drawn: is rasterize_triangle still the stub? It also needs\n"
           "  insideTriangle (A2T1), which the A2T1 tests check. Or the depth test\n"
           "  never passes: the depth buffer starts at +inf and smaller is closer,\n"
           "  so a pixel is drawn when depth < depth_buf[get_index(x, y)].\n";
  if (mismatches(yours, shifted_down(expected)) == 0)
    return "  Mistake: the (height - y) indexing bug. Your picture is the expected one\n"
           "  moved down by one row: (height - y) * width + x is the index of pixel\n"
           "  (x, y - 1), and for y = 0 it is past the end of the buffer. Use\n"
           "  set_pixel, or get_index(x, y) = (height - 1 - y) * width + x.\n";
  if (mismatches(yours, upside_down(expected)) == 0)
    return "  Your picture is upside down: y = 0 is the BOTTOM row, and row 0 of the\n"
           "  frame buffer is the top. Use set_pixel or get_index(x, y).\n";
  if (sampled_at_corners && mismatches(yours, *sampled_at_corners) == 0)
    return "  Mistake: off-by-half pixel centres. Your picture is the one you get by\n"
           "  testing the pixel corner (x, y) instead of the centre (x + 0.5, y + 0.5)\n"
           "  (or insideTriangle truncates the sample point to int).\n";
  return "";
}

std::string show(const screen_triangle& t) {
  std::ostringstream out;
  for (int i = 0; i < 3; ++i) out << (i ? ", " : "") << "(" << t.v[i].x() << ", " << t.v[i].y() << ")";
  return out.str();
}

void check_coverage(const screen_triangle& t, const raster& expected, const raster* sampled_at_corners,
                    const char* what) {
  rst::rasterizer r(kWidth, kHeight);
  if (!draw_without_exception(r, {t})) return;
  const raster yours = coverage(r);
  INFO(what << "\nThe triangle " << show(t) << " on a " << kWidth << " x " << kHeight << " image,\n'#' = pixel drawn:\n"
            << side_by_side(yours, expected) << "  ('x' = missing, '+' = extra)\n"
            << diagnose_coverage(yours, expected, sampled_at_corners));
  CHECK(mismatches(yours, expected) == 0);

  // Every drawn pixel has the triangle's colour.
  int wrong_colour = 0;
  Eigen::Vector3f example = Eigen::Vector3f::Zero();
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const Eigen::Vector3f c = r.frame_buffer()[r.get_index(x, y)];
      if (c.sum() > 0 && (c - t.color).cwiseAbs().maxCoeff() > 1e-3f) {
        ++wrong_colour;
        example = c;
      }
    }
  INFO(wrong_colour << " drawn pixels do not have the triangle's colour " << t.color.transpose() << ", e.g. "
                    << example.transpose()
                    << ((example - t.color / 255.0f).norm() < 1e-3f
                            ? "\n  That is the colour in 0..1: write t.getColor(), which is in 0..255."
                            : ""));
  CHECK(wrong_colour == 0);
}

// The counter-clockwise triangle of the coverage tests.
screen_triangle small_triangle() {
  return {{{1.3f, 1.2f, 0.5f}, {14.8f, 2.7f, 0.5f}, {6.2f, 7.3f, 0.5f}}, {200, 120, 40}};
}

// clang-format off
const raster kSmallTriangle = rows({
    "................",  // y = 7
    "......##........",
    ".....#####......",
    "....#######.....",
    "...##########...",
    "..###########...",
    "..##............",
    "................",  // y = 0
});
// clang-format on

// What the same triangle looks like when the pixel corners (x, y) are tested instead of the centres.
// clang-format off
const raster kSmallTriangleAtCorners = rows({
    "......#.........",
    "......###.......",
    ".....######.....",
    "....#########...",
    "...############.",
    "..#######.......",
    "................",
    "................",
});
// clang-format on

}  // namespace

TEST_CASE("A2T2 covers exactly the pixels whose centres are inside a small triangle", "[A2T2]") {
  check_coverage(small_triangle(), kSmallTriangle, &kSmallTriangleAtCorners, "A counter-clockwise triangle.");
}

TEST_CASE("A2T2 a clockwise triangle covers the same pixels", "[A2T2]") {
  check_coverage(reversed(small_triangle()), kSmallTriangle, &kSmallTriangleAtCorners,
                 "The same triangle with its vertices in clockwise order. Nothing drawn here,\n"
                 "but drawn in the counter-clockwise test? insideTriangle (A2T1) must accept\n"
                 "both windings, and rasterize_triangle must not skip clockwise triangles.");
}

TEST_CASE("A2T2 triangle partly off-screen: no exception and clipped coverage", "[A2T2]") {
  // The vertices are outside the image on the left, bottom, right and top.
  const screen_triangle big{{{-4.1f, 5.2f, 0.5f}, {7.4f, -3.7f, 0.5f}, {19.5f, 11.3f, 0.5f}}, {255, 255, 255}};
  // clang-format off
  const raster expected = rows({
      ".....###########",
      ".###############",
      "###############.",
      "##############..",
      "#############...",
      "############....",
      ".###########....",
      "..#########.....",
  });
  // clang-format on
  check_coverage(big, expected, nullptr, "A triangle larger than the image: clamp the bounding box to the image.");
}

TEST_CASE("A2T2 the nearer triangle wins in either drawing order", "[A2T2]") {
  // Red at depth 0.3 (nearer: smaller depth is closer) overlaps blue at depth 0.6.
  const screen_triangle red{{{0.7f, 0.7f, 0.3f}, {11.4f, 1.4f, 0.3f}, {3.2f, 7.2f, 0.3f}}, {255, 0, 0}};
  const screen_triangle blue{{{4.6f, 0.8f, 0.6f}, {15.4f, 3.0f, 0.6f}, {9.1f, 7.6f, 0.6f}}, {0, 0, 255}};
  // clang-format off
  const raster expected = rows({
      "................",
      "...R....BBB.....",
      "...RRR..BBBB....",
      "..RRRRRBBBBBB...",
      "..RRRRRRBBBBBBB.",
      ".RRRRRRRRRBBB...",
      ".RRRRRRRRRR.....",
      "................",
  });
  // clang-format on
  // clang-format off
  const raster farther_wins = rows({
      "................",
      "...R....BBB.....",
      "...RRR..BBBB....",
      "..RRRRRBBBBBB...",
      "..RRRRBBBBBBBBB.",
      ".RRRRRBBBBBBB...",
      ".RRRRBBBRRR.....",
      "................",
  });
  // clang-format on
  auto colours = [](const rst::rasterizer& r) {
    return picture(r, [](const Eigen::Vector3f& c) {
      if (c.sum() == 0) return '.';
      if (c.x() > 0 && c.y() == 0 && c.z() == 0) return 'R';
      if (c.z() > 0 && c.x() == 0 && c.y() == 0) return 'B';
      return '?';
    });
  };
  rst::rasterizer red_first(kWidth, kHeight), blue_first(kWidth, kHeight);
  if (!draw_without_exception(red_first, {red, blue}) || !draw_without_exception(blue_first, {blue, red})) return;
  const raster a = colours(red_first), b = colours(blue_first);

  const raster nothing(kHeight, std::string(kWidth, '.'));
  std::string diagnosis;
  if (mismatches(a, nothing) == 0 && mismatches(b, nothing) == 0)
    diagnosis =
        "  Nothing was drawn: is rasterize_triangle still the stub? Or the depth\n"
        "  test never passes: the buffer starts at +inf, so draw when\n"
        "  depth < depth_buf[get_index(x, y)] (smaller is closer).\n";
  else if (mismatches(a, farther_wins) == 0 && mismatches(b, farther_wins) == 0)
    diagnosis =
        "  Mistake: depth test reversed. The FARTHER triangle wins in both orders.\n"
        "  Smaller depth is closer: draw when depth < depth_buf[get_index(x, y)]\n"
        "  (the buffer starts at +infinity).\n";
  else if (mismatches(a, farther_wins) == 0 && mismatches(b, expected) == 0)
    diagnosis =
        "  The triangle drawn LAST wins in both orders: is there a depth test at\n"
        "  all? Compare with depth_buf and store the new depth when you draw.\n";
  else if (mismatches(a, expected) == 0 && mismatches(b, farther_wins) == 0)
    diagnosis =
        "  The triangle drawn FIRST wins in both orders: the depth buffer rejects\n"
        "  everything after the first triangle (is the depth compared the right way,\n"
        "  and is it the interpolated depth of the pixel?).\n";
  const bool red_first_right = mismatches(a, expected) == 0, blue_first_right = mismatches(b, expected) == 0;
  INFO(
      "Red (depth 0.3) and blue (depth 0.6) overlap; red is nearer and must win.\n"
      "  'R' = red, 'B' = blue, '.' = nothing, '?' = another colour\n"
      << "Drawn red first" << (red_first_right ? " (right):\n" : " (WRONG):\n") << side_by_side(a, expected)
      << "Drawn blue first" << (blue_first_right ? " (right):\n" : " (WRONG):\n") << side_by_side(b, expected)
      << diagnosis);
  CHECK((red_first_right && blue_first_right));
}

TEST_CASE("A2T2 stores the depth interpolated at the pixel centre", "[A2T2]") {
  // A tilted triangle: depth 0.1, 0.5 and 0.9 at its corners.
  const screen_triangle t{{{0.6f, 0.3f, 0.1f}, {15.2f, 1.1f, 0.5f}, {7.9f, 7.7f, 0.9f}}, {255, 255, 255}};
  rst::rasterizer r(kWidth, kHeight);
  if (!draw_without_exception(r, {t})) return;
  // The plane through the three corners, at (px, py): the barycentric weights (framework/barycentric.h).
  auto plane = [&](float px, float py) {
    const auto [alpha, beta, gamma] = computeBarycentric2D(px, py, t.v);
    return alpha * t.v[0].z() + beta * t.v[1].z() + gamma * t.v[2].z();
  };
  // Pixels well inside the triangle (their centres are at least 0.7 pixel from every edge).
  std::ostringstream table;
  int wrong = 0, at_corner = 0, unwritten = 0;
  for (const auto& [x, y] : {std::pair{5, 3}, {8, 2}, {7, 5}, {10, 3}, {3, 1}, {12, 2}}) {
    const float yours = r.depth_buffer()[r.get_index(x, y)];
    const float expected = plane(x + 0.5f, y + 0.5f);
    const bool right = std::abs(yours - expected) <= 1e-5f;
    wrong += !right;
    unwritten += std::isinf(yours);
    at_corner += !right && std::abs(yours - plane(float(x), float(y))) <= 1e-5f;
    table << "    pixel (" << x << ", " << y << "): expected " << expected << ", yours " << yours
          << (right ? "" : "   <- wrong") << "\n";
  }
  std::string diagnosis;
  if (wrong > 0 && unwritten == wrong)
    diagnosis = "  Nothing was stored: the depth buffer still has its cleared value +inf.\n";
  else if (wrong > 0 && at_corner == wrong)
    diagnosis =
        "  Mistake: off-by-half pixel centres. Those are the depths at the corners\n"
        "  (x, y); the sample is the centre (x + 0.5, y + 0.5).\n";
  INFO("The triangle " << show(t) << "\nwith the depths 0.1, 0.5 and 0.9 at its corners.\n"
                       << "depth_buffer() must hold the depth interpolated at each pixel CENTRE:\n"
                       << table.str() << diagnosis);
  CHECK(wrong == 0);
}
