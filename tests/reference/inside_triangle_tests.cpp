// The reference A2T1 insideTriangle and its top-left fill rule (docs/students/conventions.md: +y up, a
// pixel's centre is (x + 0.5, y + 0.5); with counter-clockwise order a left edge has dy < 0 and a
// top edge dy == 0 && dx < 0; points exactly on a left or top edge are inside, on a right or
// bottom edge outside). Then the same rule seen through draw() with the reference A2T2.
#include <catch2/catch.hpp>

#include "a2.h"
#include "rasterizer.h"
#include "support/screen_space.h"

namespace {

using tri = std::array<Eigen::Vector3f, 3>;

bool inside(float x, float y, const tri& t) { return insideTriangle(x, y, t.data()); }
tri reversed(const tri& t) { return {t[0], t[2], t[1]}; }

// The square [0.5, 4.5]^2, corners on pixel centres, split along its diagonal (0.5, 0.5)-(4.5, 4.5).
// Both halves counter-clockwise.
const tri lower_right{Eigen::Vector3f(0.5f, 0.5f, 0), Eigen::Vector3f(4.5f, 0.5f, 0), Eigen::Vector3f(4.5f, 4.5f, 0)};
const tri upper_left{Eigen::Vector3f(0.5f, 0.5f, 0), Eigen::Vector3f(4.5f, 4.5f, 0), Eigen::Vector3f(0.5f, 4.5f, 0)};

}  // namespace

TEST_CASE("A2T1 reference: a split square covers every pixel centre exactly once", "[a2][reference][fill]") {
  // Half-open square: centres with 0.5 <= x < 4.5 and 0.5 < y <= 4.5 (left and top edges in, right
  // and bottom out); centres on the diagonal belong to exactly one half.
  std::string expected_pic, got_pic;
  bool all_right = true;
  for (int y = 6; y >= -1; --y) {
    for (int x = -1; x <= 6; ++x) {
      const float px = x + 0.5f, py = y + 0.5f;
      const int expected = (px >= 0.5f && px < 4.5f && py > 0.5f && py <= 4.5f) ? 1 : 0;
      const int got = int(inside(px, py, lower_right)) + int(inside(px, py, upper_left));
      expected_pic += char('0' + expected);
      got_pic += char('0' + got);
      all_right = all_right && got == expected;
    }
    expected_pic += '\n';
    got_pic += '\n';
  }
  INFO(
      "times each centre is covered, top row first. A 2 is a pixel drawn twice (both halves claim a shared "
      "edge: no fill rule); a 0 inside the square is a crack (neither does)\nexpected:\n"
      << expected_pic << "got:\n"
      << got_pic);
  CHECK(all_right);
}

TEST_CASE("A2T1 reference: points on left and top edges are in, on right and bottom edges out",
          "[a2][reference][fill]") {
  const tri square_half = upper_left;            // left edge x = 0.5, top edge y = 4.5, diagonal
  CHECK(inside(0.5f, 2.5f, square_half));        // on the left edge
  CHECK(inside(2.5f, 4.5f, square_half));        // on the top edge
  CHECK(inside(0.5f, 4.5f, square_half));        // the top-left corner
  CHECK_FALSE(inside(2.5f, 2.5f, square_half));  // on the diagonal, a right edge of this half
  CHECK(inside(2.5f, 2.5f, lower_right));        // ... and a left edge of the other half
  CHECK_FALSE(inside(4.5f, 2.5f, lower_right));  // on the right edge
  CHECK_FALSE(inside(2.5f, 0.5f, lower_right));  // on the bottom edge
  INFO("a sub-pixel point (the course's int insideTriangle could not take it)");
  CHECK(inside(3.75f, 1.25f, lower_right));
  CHECK_FALSE(inside(1.25f, 3.75f, lower_right));
}

TEST_CASE("A2T1 reference: clockwise and counter-clockwise order give the same answer", "[a2][reference][fill]") {
  for (const tri& t : {lower_right, upper_left}) {
    for (int y = -1; y <= 6; ++y)
      for (int x = -1; x <= 6; ++x)
        for (float dx : {0.0f, 0.5f, 0.25f}) {
          const float px = x + dx, py = y + 0.5f;
          INFO("point (" << px << ", " << py << ") in triangle (" << t[0].transpose() << "), (" << t[1].transpose()
                         << "), (" << t[2].transpose() << ")");
          CHECK(inside(px, py, t) == inside(px, py, reversed(t)));
        }
  }
}

TEST_CASE("A2T1 reference: a zero-area triangle covers nothing", "[a2][reference][fill]") {
  const tri line{Eigen::Vector3f(0.5f, 0.5f, 0), Eigen::Vector3f(2.5f, 2.5f, 0), Eigen::Vector3f(4.5f, 4.5f, 0)};
  const tri point{Eigen::Vector3f(1.5f, 1.5f, 0), Eigen::Vector3f(1.5f, 1.5f, 0), Eigen::Vector3f(1.5f, 1.5f, 0)};
  for (float p : {0.5f, 1.5f, 2.5f, 3.0f, 4.5f}) {
    INFO("point (" << p << ", " << p << ") lies on the degenerate triangle");
    CHECK_FALSE(inside(p, p, line));
    CHECK_FALSE(inside(p, p, point));
  }
}

TEST_CASE("A2T2 reference through draw(): the fill rule decides pixels whose centre is on an edge",
          "[a2][reference][fill]") {
  // The square [2, 10.5] x [2, 10.5] as two counter-clockwise triangles. Centres at x = 10.5 are
  // on the right edge (out), centres at y = 10.5 on the top edge (in): pixels x in 2..9, y in 2..10.
  rst::rasterizer r(16, 16);
  const Eigen::Vector3f w(255, 255, 255);
  kit_test::draw_screen(r, {{2, 2, 0.5f}, {10.5f, 2, 0.5f}, {10.5f, 10.5f, 0.5f}, {2, 10.5f, 0.5f}},
                        {{0, 1, 2}, {0, 2, 3}}, {w, w, w, w});
  const std::string expected =
      kit_test::ascii(16, 16, [](int x, int y) { return x >= 2 && x <= 9 && y >= 2 && y <= 10 ? '#' : '.'; });
  INFO("expected (top row first):\n" << expected << "got:\n" << kit_test::ascii(r));
  CHECK(kit_test::ascii(r) == expected);
}
