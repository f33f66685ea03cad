// rst::draw_line and rst::clip_segment (framework/course/line.h).
#include <catch2/catch.hpp>
#include <limits>
#include <set>
#include <utility>
#include <vector>

#include "line.h"
#include "support/screen_space.h"

namespace {

constexpr int W = 16, H = 12;
using pixel_set = std::set<std::pair<int, int>>;

struct drawn {
  std::vector<std::pair<int, int>> order;
  pixel_set pixels;
  int outside = 0;  // plots outside [0, W) x [0, H)
};

drawn line(Eigen::Vector2f a, Eigen::Vector2f b) {
  drawn d;
  rst::draw_line(a, b, W, H, [&](int x, int y) {
    if (x < 0 || x >= W || y < 0 || y >= H) ++d.outside;
    d.order.emplace_back(x, y);
    d.pixels.emplace(x, y);
  });
  return d;
}

std::string picture(const pixel_set& p) {
  return kit_test::ascii(W, H, [&](int x, int y) { return p.count({x, y}) ? '#' : '.'; });
}

void check_pixels(const drawn& d, const pixel_set& expected) {
  INFO("expected (top row first):\n" << picture(expected) << "got:\n" << picture(d.pixels));
  CHECK(d.pixels == expected);
  CHECK(d.order.size() == d.pixels.size());  // each pixel once
  CHECK(d.outside == 0);
}

// Every row (steep) or column (shallow) between the ends has exactly one pixel, and each step
// moves to an 8-neighbour: a Bresenham line has no gaps and no doubled pixels.
void check_connected(const drawn& d) {
  for (size_t i = 1; i < d.order.size(); ++i) {
    INFO("step " << i << " from (" << d.order[i - 1].first << ", " << d.order[i - 1].second << ") to ("
                 << d.order[i].first << ", " << d.order[i].second << ")");
    CHECK(std::abs(d.order[i].first - d.order[i - 1].first) <= 1);
    CHECK(std::abs(d.order[i].second - d.order[i - 1].second) <= 1);
  }
}

}  // namespace

TEST_CASE("draw_line includes both end pixels", "[line]") {
  SECTION("horizontal: (2.5, 3.5) to (7.5, 3.5) is pixels x = 2..7 of row 3") {
    check_pixels(line({2.5f, 3.5f}, {7.5f, 3.5f}), {{2, 3}, {3, 3}, {4, 3}, {5, 3}, {6, 3}, {7, 3}});
  }
  SECTION("vertical: (4.5, 1.5) to (4.5, 5.5) is pixels y = 1..5 of column 4") {
    check_pixels(line({4.5f, 1.5f}, {4.5f, 5.5f}), {{4, 1}, {4, 2}, {4, 3}, {4, 4}, {4, 5}});
  }
  SECTION("diagonal: (1.5, 1.5) to (5.5, 5.5) is the pixels (i, i), i = 1..5") {
    check_pixels(line({1.5f, 1.5f}, {5.5f, 5.5f}), {{1, 1}, {2, 2}, {3, 3}, {4, 4}, {5, 5}});
  }
  SECTION("a single point is its pixel") { check_pixels(line({3.2f, 4.9f}, {3.7f, 4.1f}), {{3, 4}}); }
}

TEST_CASE("draw_line of a steep line has one pixel per row, no gaps", "[line]") {
  // From pixel (2, 1) to pixel (4, 9): 9 rows, x moves by 2 in total.
  const drawn d = line({2.5f, 1.5f}, {4.5f, 9.5f});
  REQUIRE(d.order.size() == 9);
  CHECK(d.order.front() == std::make_pair(2, 1));
  CHECK(d.order.back() == std::make_pair(4, 9));
  std::set<int> rows;
  for (auto [x, y] : d.order) rows.insert(y);
  CHECK(rows.size() == 9);
  check_connected(d);
  CHECK(d.outside == 0);
}

TEST_CASE("draw_line gives the same pixels in both directions (lines without ties)", "[line]") {
  const std::vector<std::pair<Eigen::Vector2f, Eigen::Vector2f>> lines{{{2.5f, 3.5f}, {7.5f, 3.5f}},
                                                                       {{1.5f, 1.5f}, {5.5f, 5.5f}},
                                                                       {{2.5f, 1.5f}, {5.5f, 10.5f}},
                                                                       {{0.5f, 0.5f}, {13.5f, 4.5f}},
                                                                       {{12.5f, 1.5f}, {1.5f, 8.5f}}};
  for (const auto& [a, b] : lines) {
    INFO("line (" << a.transpose() << ") - (" << b.transpose() << ")");
    const drawn forward = line(a, b), backward = line(b, a);
    INFO("forward:\n" << picture(forward.pixels) << "backward:\n" << picture(backward.pixels));
    CHECK(forward.pixels == backward.pixels);
  }
}

// When the ideal line passes exactly half-way between two pixels, Bresenham's error term breaks
// the tie towards the start point's side, so a wireframe edge shared by two counter-clockwise
// triangles (drawn once in each direction) would get two different pixel sets. draw_line
// normalises the direction before stepping (it always starts from the lower end).
TEST_CASE("draw_line gives the same pixels in both directions (half-way ties)", "[line]") {
  // Pixel (0, 0) to pixel (2, 1): the middle column x = 1 is exactly half-way between rows 0 and 1.
  const drawn forward = line({0.5f, 0.5f}, {2.5f, 1.5f}), backward = line({2.5f, 1.5f}, {0.5f, 0.5f});
  INFO("forward:\n" << picture(forward.pixels) << "backward:\n" << picture(backward.pixels));
  CHECK(forward.pixels == backward.pixels);
}

TEST_CASE("draw_line clips lines partly outside the image and never plots outside", "[line]") {
  SECTION("a horizontal line entering from the left: only x = 0..5 of row 3") {
    check_pixels(line({-10.5f, 3.5f}, {5.5f, 3.5f}), {{0, 3}, {1, 3}, {2, 3}, {3, 3}, {4, 3}, {5, 3}});
  }
  SECTION("a diagonal crossing the whole image, both ends outside: the pixels (i, i), i = 0..11") {
    // y = x + 1/4 enters at (0, 1/4) in pixel (0, 0) and leaves through the top at (11.75, 12),
    // in pixel (11, 11).
    pixel_set expected;
    for (int i = 0; i < H; ++i) expected.emplace(i, i);
    check_pixels(line({-20, -19.75f}, {40, 40.25f}), expected);
  }
  SECTION("a line ending exactly on the right border x = width belongs to the last column") {
    check_pixels(line({13.5f, 2.5f}, {float(W), 2.5f}), {{13, 2}, {14, 2}, {15, 2}});
  }
  SECTION("lines with huge coordinates are still inside") {
    const drawn d = line({-1e7f, 5.5f}, {1e7f, 6.5f});
    CHECK(d.outside == 0);
    CHECK(!d.pixels.empty());
  }
}

TEST_CASE("draw_line draws nothing for lines wholly outside the image", "[line]") {
  CHECK(line({-5, -5}, {-1, -8}).pixels.empty());                    // below-left
  CHECK(line({W + 1.0f, 2}, {W + 5.0f, 9}).pixels.empty());          // right
  CHECK(line({-3, H + 2.0f}, {W + 3.0f, H + 1.0f}).pixels.empty());  // above, spanning the width
  const float kNaN = std::numeric_limits<float>::quiet_NaN();
  CHECK(line({kNaN, 1}, {3, 3}).pixels.empty());
}

TEST_CASE("clip_segment clips to [0, width] x [0, height]", "[line]") {
  SECTION("inside: unchanged") {
    Eigen::Vector2f a(1, 2), b(5, 7);
    REQUIRE(rst::clip_segment(a, b, W, H));
    CHECK(a == Eigen::Vector2f(1, 2));
    CHECK(b == Eigen::Vector2f(5, 7));
  }
  SECTION("one end outside: moved onto the border along the segment") {
    // (4, 6) to (24, 6) leaves through x = 16.
    Eigen::Vector2f a(4, 6), b(24, 6);
    REQUIRE(rst::clip_segment(a, b, W, H));
    CHECK(a == Eigen::Vector2f(4, 6));
    CHECK((b - Eigen::Vector2f(16, 6)).norm() <= 1e-5f);
  }
  SECTION("both ends outside, crossing: both moved onto the border") {
    // y = x from (-4, -4) to (20, 20) enters at (0, 0) and leaves at (12, 12) (the top, H = 12).
    Eigen::Vector2f a(-4, -4), b(20, 20);
    REQUIRE(rst::clip_segment(a, b, W, H));
    CHECK((a - Eigen::Vector2f(0, 0)).norm() <= 1e-5f);
    CHECK((b - Eigen::Vector2f(12, 12)).norm() <= 1e-5f);
  }
  SECTION("wholly outside, or passing beside a corner: false") {
    Eigen::Vector2f a(-4, 2), b(-1, 9);
    CHECK_FALSE(rst::clip_segment(a, b, W, H));
    Eigen::Vector2f c(-2, 1), d(1, -2);  // the line x + y = -1 misses the corner (0, 0)
    CHECK_FALSE(rst::clip_segment(c, d, W, H));
  }
  SECTION("a segment lying on the border is kept") {
    Eigen::Vector2f a(0, 1), b(0, 10);
    CHECK(rst::clip_segment(a, b, W, H));
  }
}

TEST_CASE("a line leaving through the top-right corner ends in the corner pixel, without a kink", "[line]") {
  // From (4, 0) at 45 degrees the line leaves the 16 x 12 image exactly at the corner (16, 12):
  // every pixel is on the diagonal x = y + 4, the last one (15, 11). Clamping x and y on their own
  // at the border would end it at (15, 11) after a sideways step, or at (16 -> 15, 12 -> 11) with a
  // doubled pixel.
  const drawn d = line({4.0f, 0.0f}, {40.0f, 36.0f});
  pixel_set expected;
  for (int y = 0; y < H; ++y) expected.emplace(y + 4, y);
  check_pixels(d, expected);
  check_connected(d);
}
