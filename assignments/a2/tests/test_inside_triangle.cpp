// A2T1: insideTriangle(x, y, v), called directly with screen-space vertices.
// No point tested here is within 0.03 pixel of an edge, except in the zero-area and fill-rule
// tests, which are about points exactly on edges (coordinates like 3.5 are exact in float).
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <vector>

#include "a2.h"

namespace {

struct triangle {
  Eigen::Vector3f v[3];
};

triangle make(float x0, float y0, float x1, float y1, float x2, float y2) {
  return {{Eigen::Vector3f(x0, y0, 0), Eigen::Vector3f(x1, y1, 0), Eigen::Vector3f(x2, y2, 0)}};
}

triangle reversed(triangle t) {
  std::swap(t.v[1], t.v[2]);
  return t;
}

std::string show(const triangle& t) {
  std::ostringstream out;
  for (int i = 0; i < 3; ++i) out << (i ? ", " : "") << "(" << t.v[i].x() << ", " << t.v[i].y() << ")";
  return out.str();
}

struct probe {
  float x, y;
  bool inside;
};

// Asks insideTriangle about every probe; returns the wrong answers, one line each.
std::string wrong_answers(const triangle& t, const std::vector<probe>& probes, int* count) {
  std::ostringstream out;
  *count = 0;
  for (const probe& p : probes) {
    const bool yours = insideTriangle(p.x, p.y, t.v);
    if (yours == p.inside) continue;
    ++*count;
    out << "    (" << p.x << ", " << p.y << "): expected " << (p.inside ? "inside" : "outside") << ", yours "
        << (yours ? "inside" : "outside") << "\n";
  }
  return out.str();
}

// The counter-clockwise triangle (1, 1), (9, 2), (4, 7) and points 0.1 pixel inside and outside
// each edge (from the edge's midpoint), well inside, and well outside.
const triangle kTriangle = make(1, 1, 9, 2, 4, 7);
const std::vector<probe> kProbes{
    {4.99f, 1.6f, true},   {5.01f, 1.4f, false},   // edge (1, 1) -> (9, 2)
    {6.43f, 4.43f, true},  {6.57f, 4.57f, false},  // edge (9, 2) -> (4, 7)
    {2.59f, 3.96f, true},  {2.41f, 4.04f, false},  // edge (4, 7) -> (1, 1)
    {4.6f, 3.3f, true},    {2.2f, 1.6f, true},    {8.2f, 2.3f, true},  {4.0f, 6.6f, true},    {0.0f, 0.0f, false},
    {10.0f, 10.0f, false}, {5.0f, 1.2f, false},   {1.5f, 3.0f, false}, {-4.6f, -3.3f, false},
};

}  // namespace

TEST_CASE("A2T1 points inside and outside a counter-clockwise triangle", "[A2T1]") {
  int wrong = 0;
  const std::string report = wrong_answers(kTriangle, kProbes, &wrong);
  INFO("insideTriangle with the triangle " << show(kTriangle) << " (counter-clockwise)\n"
                                           << wrong << " wrong answers:\n"
                                           << report);
  CHECK(wrong == 0);
}

TEST_CASE("A2T1 a clockwise triangle covers the same points", "[A2T1]") {
  // The same vertices in the other order: the triangle is the same set of points.
  const triangle cw = reversed(kTriangle);
  int wrong = 0, wrong_ccw = 0;
  const std::string report = wrong_answers(cw, kProbes, &wrong);
  wrong_answers(kTriangle, kProbes, &wrong_ccw);
  bool insides_missed = false;
  for (const probe& p : kProbes) insides_missed |= p.inside && !insideTriangle(p.x, p.y, cw.v);
  INFO("insideTriangle with the triangle "
       << show(cw) << " (clockwise)\n"
       << wrong << " wrong answers:\n"
       << report
       << (wrong_ccw == 0 && insides_missed ? "  Mistake: only one winding accepted. Your test finds the "
                                              "points inside the\n  counter-clockwise order but not the "
                                              "clockwise one: the point is\n  inside when the three cross "
                                              "products all have the SAME sign,\n  all positive or all "
                                              "negative.\n"
                                            : ""));
  CHECK(wrong == 0);
}

TEST_CASE("A2T1 samples between integers are not rounded", "[A2T1]") {
  // The rasterizer asks at pixel centres (x + 0.5, y + 0.5) and, for A2T3, at quarter positions:
  // every point here has a different answer than the integer point (int(x), int(y)).
  const triangle thin = make(2.2f, 1.1f, 5.9f, 1.4f, 3.1f, 4.8f);
  const std::vector<probe> probes{{2.5f, 1.5f, true},  {4.5f, 1.5f, true},    {5.5f, 1.5f, true},
                                  {3.5f, 4.5f, false}, {3.75f, 4.25f, false}, {5.25f, 2.25f, false}};
  int wrong = 0;
  const std::string report = wrong_answers(thin, probes, &wrong);
  bool like_truncation = true;  // every answer is the one for (int(x), int(y))
  for (const probe& p : probes) like_truncation &= insideTriangle(p.x, p.y, thin.v) == !p.inside;
  INFO("insideTriangle with the triangle "
       << show(thin) << "\n"
       << wrong << " wrong answers:\n"
       << report
       << (like_truncation ? "  Mistake: int truncation of the sample point. Every answer "
                             "is the one for\n  (int(x), int(y)): keep x and y as float "
                             "(the course skeleton's\n  insideTriangle(int x, int y) cannot "
                             "test pixel centres).\n"
                           : ""));
  CHECK(wrong == 0);
}

TEST_CASE("A2T1 a zero-area triangle contains no point", "[A2T1]") {
  // First a real triangle, so that this test cannot pass by answering "outside" to everything.
  const triangle real = make(1, 1, 9, 1, 1, 9);
  {
    INFO("insideTriangle(3, 3) with the triangle " << show(real) << ": expected inside");
    CHECK(insideTriangle(3, 3, real.v));
  }
  const triangle flat[] = {make(1, 1, 5, 5, 9, 9), make(2, 2, 2, 2, 6, 3), make(4, 4, 4, 4, 4, 4)};
  for (const triangle& t : flat)
    for (const Eigen::Vector2f& p : {Eigen::Vector2f(3, 3), Eigen::Vector2f(4, 4), Eigen::Vector2f(4, 2.5f)}) {
      INFO("insideTriangle(" << p.x() << ", " << p.y() << ") with the zero-area triangle " << show(t)
                             << ": expected outside\n  (collinear or repeated vertices have no inside; the "
                                "cross products are all 0 there)");
      CHECK_FALSE(insideTriangle(p.x(), p.y(), t.v));
    }
}

namespace {

// How many of the two triangles contain each pixel centre (x + 0.5, y + 0.5) of an 8 x 8 grid, as
// a picture (top row first): '0', '1' or '2'.
std::vector<std::string> counts(const triangle& a, const triangle& b) {
  std::vector<std::string> rows;
  for (int y = 7; y >= 0; --y) {
    std::string row;
    for (int x = 0; x < 8; ++x)
      row += char('0' + insideTriangle(x + 0.5f, y + 0.5f, a.v) + insideTriangle(x + 0.5f, y + 0.5f, b.v));
    rows.push_back(row);
  }
  return rows;
}

// Checks two triangles that share an edge through pixel centres. `union_inside(cx, cy)` is +1
// strictly inside the shape the two make together, 0 on its outline, -1 outside. Every centre
// strictly inside (including those on the shared edge) must be in exactly one triangle, every
// centre outside in none; centres on the outline are not checked ('?').
void check_shared_edge(const std::string& name, const triangle& a, const triangle& b,
                       int (*union_inside)(float, float)) {
  const std::vector<std::string> yours = counts(a, b);
  std::vector<std::string> expected(8, std::string(8, '0'));
  int wrong = 0, both = 0, neither = 0;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const int where = union_inside(x + 0.5f, y + 0.5f);
      char& e = expected[7 - y][x];
      e = where > 0 ? '1' : where == 0 ? '?' : '0';
      const char got = yours[7 - y][x];
      if (e == '?' || got == e) continue;
      ++wrong;
      if (e == '1' && got == '2') ++both;
      if (e == '1' && got == '0') ++neither;
    }
  std::ostringstream picture;
  picture << "How many of the two triangles contain each pixel centre (x + 0.5, y + 0.5):\n"
          << "  yours      expected\n";
  for (int i = 0; i < 8; ++i) picture << "  " << yours[i] << "   " << expected[i] << "   y=" << 7 - i << "\n";
  picture << "  01234567   01234567   = x\n";
  INFO(name << "\n  triangle a: " << show(a) << "\n  triangle b: " << show(b) << "\n"
            << picture.str() << "  ('?' = on the outline of the pair, not checked)\n"
            << (both ? "  Centres on the shared edge are in BOTH triangles: an edge test with\n"
                       "  >= 0 on every edge counts them twice (the seam is drawn twice).\n"
                     : "")
            << (neither ? "  Centres on the shared edge are in NEITHER triangle: an edge test with\n"
                          "  > 0 on every edge drops them (a crack between the triangles).\n"
                        : "")
            << (both || neither ? "  The top-left rule: a point on an edge is inside for a top or left edge\n"
                                  "  only (docs/conventions.md, Fill rule).\n"
                                : ""));
  CHECK(wrong == 0);
}

int in_square(float x, float y) {  // the square [0.5, 6.5]^2
  if (x > 0.5f && x < 6.5f && y > 0.5f && y < 6.5f) return 1;
  return (x >= 0.5f && x <= 6.5f && y >= 0.5f && y <= 6.5f) ? 0 : -1;
}

int in_diamond(float x, float y) {  // |x - 3.5| + |y - 3.5| <= 3
  const float d = std::abs(x - 3.5f) + std::abs(y - 3.5f);
  return d < 3 ? 1 : d == 3 ? 0 : -1;
}

}  // namespace

TEST_CASE("A2T1 top-left rule: a centre on a shared edge is in exactly one triangle", "[A2T1]") {
  // Three pairs of triangles whose shared edge runs through pixel centres: diagonal, horizontal
  // and vertical. Each pair is checked as given (counter-clockwise) and with both triangles
  // reversed (clockwise): the winding must not change the answer.
  struct pair {
    const char* name;
    triangle a, b;
    int (*shape)(float, float);
  };
  const pair pairs[] = {
      {"diagonal edge (0.5, 0.5)-(6.5, 6.5)", make(0.5f, 0.5f, 6.5f, 0.5f, 6.5f, 6.5f),
       make(0.5f, 0.5f, 6.5f, 6.5f, 0.5f, 6.5f), in_square},
      {"horizontal edge y = 3.5", make(0.5f, 3.5f, 6.5f, 3.5f, 3.5f, 6.5f), make(0.5f, 3.5f, 3.5f, 0.5f, 6.5f, 3.5f),
       in_diamond},
      {"vertical edge x = 3.5", make(3.5f, 0.5f, 6.5f, 3.5f, 3.5f, 6.5f), make(3.5f, 0.5f, 3.5f, 6.5f, 0.5f, 3.5f),
       in_diamond},
  };
  for (const pair& p : pairs) {
    check_shared_edge(std::string(p.name) + ", counter-clockwise", p.a, p.b, p.shape);
    check_shared_edge(std::string(p.name) + ", clockwise", reversed(p.a), reversed(p.b), p.shape);
  }
}
