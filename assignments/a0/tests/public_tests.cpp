// Public tests of Assignment 0. Each TEST_CASE names its task id first and is tagged with it; run
// one task's tests with
//   build/bin/a0_tests "[A0T1]"
// Tolerances: 1e-4 per component for transforms, vectors and filters of small numbers (float
// rounding is far smaller), stated again in each test.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>
#include <vector>

#include "a0.h"
#include "check.h"

using a0_check::check_close;
using a0_check::check_image;
using a0_check::mistake;
using a0_check::scalar_mistake;
using a0_check::vec;
using V2 = Eigen::Vector2f;
using V3 = Eigen::Vector3f;

namespace {

constexpr float kTol = 1e-4f;
constexpr double kPi = 3.14159265358979323846;

// The test's own rotation, to predict the classic mistakes' answers.
V2 rotated(const V2& p, double angle_radians) {
  const double c = std::cos(angle_radians), s = std::sin(angle_radians);
  return V2(float(c * p.x() - s * p.y()), float(s * p.x() + c * p.y()));
}
double rad(double degrees) { return degrees * kPi / 180.0; }

V2 apply(const Eigen::Matrix3f& m, const V2& p) { return (m * V3(p.x(), p.y(), 1)).head<2>(); }

// Mistakes of a rotation of p by `degrees`, as (x, y) pairs.
std::vector<mistake> rotation_mistakes(const V2& p, double degrees, const V2& t = V2::Zero()) {
  return {{rotated(p, -rad(degrees)) + t, "rotated clockwise (the sin terms have the wrong signs)"},
          {rotated(p, degrees) + t, "degrees passed to std::cos / std::sin (they take radians: angle * pi / 180)"},
          {p + t, "no rotation at all (the identity matrix)"}};
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// A0T1 rotate_then_translate

TEST_CASE("A0T1 rotate then translate: the course's warm-up", "[A0T1]") {
  // P = (2, 1) rotated by 45 degrees about the origin, then translated by (1, 2). Tolerance 1e-4
  // per component.
  const V3 got = rotate_then_translate(V3(2, 1, 1), 45, 1, 2);
  const V2 t(1, 2), p(2, 1);
  std::vector<mistake> m = rotation_mistakes(p, 45, t);
  m.push_back({rotated(p + t, rad(45)), "translated first, then rotated: in T * R * p, R acts first"});
  m.push_back({p, "the point came back unchanged (the stub)"});
  check_close("rotate_then_translate((2, 1, 1), 45, 1, 2), the (x, y) part", got.head<2>(), V2(1.70711f, 4.12132f),
              kTol, m);
  check_close("its w component (a point stays a point)", got.z(), 1.0f, kTol);
}

TEST_CASE("A0T1 rotate then translate: other angles and offsets", "[A0T1]") {
  // tolerance 1e-4 per component
  struct example {
    V2 p;
    float angle, tx, ty;
  };
  for (const example& e : {example{{1, 0}, 90, 0, 0}, example{{1, 2}, 180, 3, -1}, example{{0, 0}, 30, -2, 5},
                           example{{3, 4}, -60, 0.5f, 0.25f}, example{{2, 1}, 0, 1, 2}}) {
    const V2 t(e.tx, e.ty);
    const V3 got = rotate_then_translate(V3(e.p.x(), e.p.y(), 1), e.angle, e.tx, e.ty);
    std::vector<mistake> m = rotation_mistakes(e.p, e.angle, t);
    m.push_back({rotated(e.p + t, rad(e.angle)), "translated first, then rotated: in T * R * p, R acts first"});
    m.push_back({rotated(e.p, rad(e.angle)), "rotated but not translated"});
    check_close(fmt::format("rotate_then_translate({}, {} degrees, {}, {})", a0_check::in(e.p), e.angle, e.tx, e.ty),
                got.head<2>(), rotated(e.p, rad(e.angle)) + t, kTol, m);
  }
}

TEST_CASE("A0T1 rotate then translate: w is used as given (a direction is not translated)", "[A0T1]") {
  // tolerance 1e-4 per component
  check_close("rotate_then_translate((1, 0, 0), 90, 5, 7): a direction (w = 0) is only rotated",
              rotate_then_translate(V3(1, 0, 0), 90, 5, 7), V3(0, 1, 0), kTol,
              {{V3(5, 8, 0), "translated a direction: the translation column is multiplied by w, do not add t"},
               {V3(5, 8, 1), "forced w to 1: use the w of p as given"},
               {V3(1, 0, 0), "the direction came back unchanged (the stub)"}});
  check_close("rotate_then_translate((2, 0, 2), 90, 1, 1): the point (1, 0) with w = 2",
              rotate_then_translate(V3(2, 0, 2), 90, 1, 1), V3(2, 4, 2), kTol,
              {{V3(1, 3, 2), "added t instead of multiplying by the matrix (t must be scaled by w)"},
               {V3(1, 3, 1), "forced w to 1: use the w of p as given"}});
}

// ---------------------------------------------------------------------------------------------
// A0T2 vectors

TEST_CASE("A0T2 dot product", "[A0T2]") {
  // tolerance 1e-4
  check_close("dot_product((1, 2, 3), (4, 5, 6))", dot_product(V3(1, 2, 3), V3(4, 5, 6)), 32.0f, kTol);
  check_close("dot_product((1, -2, 0.5), (-3, 4, 2))", dot_product(V3(1, -2, 0.5f), V3(-3, 4, 2)), -10.0f, kTol,
              {scalar_mistake(10.0f, "lost the sign (abs?)")});
  check_close("dot_product((1, 0, 0), (0, 1, 0)) of perpendicular vectors", dot_product(V3(1, 0, 0), V3(0, 1, 0)), 0.0f,
              kTol);
  check_close("dot_product((0, 0, 2), (0, 0, 3)) uses z too", dot_product(V3(0, 0, 2), V3(0, 0, 3)), 6.0f, kTol,
              {scalar_mistake(0.0f, "the z components were left out (or the stub)")});
}

TEST_CASE("A0T2 angle between two vectors in radians", "[A0T2]") {
  // tolerance 1e-4 radians
  struct example {
    V3 a, b;
    double degrees;
  };
  for (const example& e :
       {example{{1, 0, 0}, {0, 1, 0}, 90}, example{{1, 0, 0}, {1, 1, 0}, 45}, example{{3, 0, 0}, {0, 0, 0.5f}, 90},
        example{{2, 0, 0}, {-1, 1.7320508f, 0}, 120}, example{{1, 2, 3}, {4, 5, 6}, 12.933154}}) {
    const float cosine = e.a.dot(e.b);
    check_close(fmt::format("angle_between({}, {})", a0_check::in(e.a), a0_check::in(e.b)), angle_between(e.a, e.b),
                float(rad(e.degrees)), kTol,
                {scalar_mistake(float(e.degrees), "returned degrees: the contract asks for radians"),
                 scalar_mistake(float(std::cos(rad(e.degrees))), "returned the cosine: take std::acos of it"),
                 scalar_mistake(std::acos(std::fmax(-1.0f, std::fmin(1.0f, cosine))),
                                "forgot to divide the dot product by |a| |b|")});
  }
}

TEST_CASE("A0T2 angle of parallel and opposite vectors is 0 or pi and never NaN", "[A0T2]") {
  // tolerance 1e-3 radians: near 0 and pi, acos turns a float rounding of 1e-7 into an angle of 5e-4
  INFO("a NaN here means the cosine was a hair above 1 or below -1: clamp it to [-1, 1] before std::acos");
  for (const V3& a : {V3(0.1f, 0.7f, 0.3f), V3(1, 1, 1), V3(0.3f, -0.6f, 0.9f), V3(3, 4, 0)})
    for (float k : {1.0f, 3.0f, 0.37f}) {
      check_close(fmt::format("angle_between({}, {} times it)", a0_check::in(a), k), angle_between(a, k * a), 0.0f,
                  1e-3f);
      check_close(fmt::format("angle_between({}, {} times it)", a0_check::in(a), -k), angle_between(a, -k * a),
                  float(kPi), 1e-3f, {scalar_mistake(0.0f, "the sign of the dot product was lost, or the stub")});
    }
}

TEST_CASE("A0T2 angle with a zero vector throws std::invalid_argument", "[A0T2]") {
  CHECK_THROWS_AS(angle_between(V3(0, 0, 0), V3(1, 0, 0)), std::invalid_argument);
  CHECK_THROWS_AS(angle_between(V3(1, 2, 3), V3(0, 0, 0)), std::invalid_argument);
}

TEST_CASE("A0T2 projection of b onto a: b_perp = (a_hat . b) a_hat", "[A0T2]") {
  // tolerance 1e-4 per component
  struct example {
    V3 b, a, expected;
  };
  for (const example& e : {example{{4, 5, 6}, {1, 2, 3}, {2.285714f, 4.571429f, 6.857143f}},
                           example{{2, 3, 0}, {5, 0, 0}, {2, 0, 0}}, example{{-1, 1, 0}, {1, 0, 0}, {-1, 0, 0}},
                           example{{0, 0, 7}, {0, 3, 0}, {0, 0, 0}}, example{{1, 1, 1}, {0, 0, -2}, {0, 0, 1}}}) {
    const V3 swapped = e.b.dot(e.a) / e.b.squaredNorm() * e.b;
    check_close(fmt::format("project_onto(b = {}, a = {})", a0_check::in(e.b), a0_check::in(e.a)),
                project_onto(e.b, e.a), e.expected, kTol,
                {{e.a.dot(e.b) * e.a, "(a . b) a without normalising a: it is |a|^2 times too long"},
                 {e.a.dot(e.b) / e.a.norm() * e.a, "normalised only once: (a_hat . b) a is |a| times too long"},
                 {swapped, "projected a onto b: project_onto(b, a) projects its first argument onto the second"},
                 {e.b - e.expected, "returned the perpendicular part b - b_perp"}});
  }
}

TEST_CASE("A0T2 projection onto the zero vector throws std::invalid_argument", "[A0T2]") {
  CHECK_THROWS_AS(project_onto(V3(1, 2, 3), V3(0, 0, 0)), std::invalid_argument);
}

TEST_CASE("A0T2 cross product is right-handed: x cross y = z", "[A0T2]") {
  // tolerance 1e-4 per component
  struct example {
    V3 a, b, expected;
  };
  for (const example& e : {example{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, example{{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},
                           example{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, example{{1, 2, 3}, {4, 5, 6}, {-3, 6, -3}},
                           example{{2, -1, 0.5f}, {2, -1, 0.5f}, {0, 0, 0}}}) {
    check_close(fmt::format("cross_product({}, {})", a0_check::in(e.a), a0_check::in(e.b)), cross_product(e.a, e.b),
                e.expected, kTol,
                {{-e.expected, "b x a instead of a x b (or a left-handed formula): the sign is flipped"}});
  }
}

// ---------------------------------------------------------------------------------------------
// A0T3 point_in_triangle

namespace {

// The test's own oracle: barycentric coordinates of p, all > 0 when p is strictly inside.
// Returns the smallest of the three, in units of the triangle's size (0 on an edge).
double barycentric_min(const V2& p, const V2& a, const V2& b, const V2& c) {
  Eigen::Matrix2d m;
  m << double(b.x()) - a.x(), double(c.x()) - a.x(), double(b.y()) - a.y(), double(c.y()) - a.y();
  const Eigen::Vector2d uv = m.inverse() * Eigen::Vector2d(double(p.x()) - a.x(), double(p.y()) - a.y());
  return std::min({1.0 - uv.x() - uv.y(), uv.x(), uv.y()});
}

void check_inside(const V2& p, const V2& a, const V2& b, const V2& c, bool expected, const char* hint = "") {
  const bool got = point_in_triangle(p, a, b, c);
  if (got == expected) {
    SUCCEED();
    return;
  }
  FAIL_CHECK(fmt::format("point_in_triangle({}, triangle {} {} {}): expected {}, got {}{}", a0_check::in(p),
                         a0_check::in(a), a0_check::in(b), a0_check::in(c), expected ? "inside" : "outside",
                         got ? "inside" : "outside", hint));
}

}  // namespace

TEST_CASE("A0T3 point in triangle: counter-clockwise triangles", "[A0T3]") {
  const V2 a(0, 0), b(4, 0), c(0, 4);
  check_inside({1, 1}, a, b, c, true);
  check_inside({0.5f, 3}, a, b, c, true);
  check_inside({3, 3}, a, b, c, false);
  check_inside({-1, 1}, a, b, c, false);
  check_inside({1, -0.5f}, a, b, c, false);
  // A tilted triangle, every point of a grid against the test's barycentric oracle (points within
  // 1e-3 of an edge are skipped: they belong to the next test).
  const V2 p(0.5f, 0.5f), q(3.2f, 1.1f), r(1.4f, 2.9f);
  int wrong = 0;
  for (float y = -0.05f; y < 3.2f; y += 0.1f)
    for (float x = -0.05f; x < 3.6f; x += 0.1f) {
      const double d = barycentric_min({x, y}, p, q, r);
      if (std::abs(d) < 1e-3) continue;
      if (point_in_triangle({x, y}, p, q, r) != (d > 0) && ++wrong <= 5)
        check_inside({x, y}, p, q, r, d > 0, " (grid over the triangle (0.5, 0.5) (3.2, 1.1) (1.4, 2.9))");
    }
  INFO(wrong << " grid points of the tilted triangle answered wrongly (the first five are shown)");
  CHECK(wrong == 0);
}

TEST_CASE("A0T3 point in triangle: clockwise triangles cover the same points", "[A0T3]") {
  const char* hint =
      "\n  for a clockwise triangle all three z components are negative: test 'all the same sign', not "
      "'all positive'";
  const V2 a(0, 0), b(4, 0), c(0, 4);
  check_inside({1, 1}, a, c, b, true, hint);
  check_inside({0.5f, 3}, c, b, a, true, hint);
  check_inside({3, 3}, a, c, b, false);
  check_inside({-1, 1}, b, a, c, false);
  const V2 p(0.5f, 0.5f), q(3.2f, 1.1f), r(1.4f, 2.9f);
  check_inside({1.7f, 1.5f}, p, r, q, true, hint);
  check_inside({3, 2.5f}, p, r, q, false);
}

TEST_CASE("A0T3 point in triangle: strictly inside (on an edge or a vertex is outside)", "[A0T3]") {
  const char* on_edge =
      "\n  the point is exactly on an edge (a z component is 0): the contract says outside, use > 0 and "
      "< 0, not >= and <=";
  const V2 a(0, 0), b(4, 0), c(0, 4);
  check_inside({2, 0.001f}, a, b, c, true);
  check_inside({0.001f, 2}, a, c, b, true);
  check_inside({2, 0}, a, b, c, false, on_edge);
  check_inside({2, 2}, a, b, c, false, on_edge);
  check_inside({0, 4}, a, b, c, false, "\n  the point is a vertex: outside by the contract");
  check_inside({2, -0.001f}, a, b, c, false);
  check_inside({0.5f, 0.5f}, {0, 0}, {1, 1}, {2, 2}, false, "\n  a zero-area triangle contains no point");
}

// ---------------------------------------------------------------------------------------------
// A0T4 linear maps

namespace {

void check_bottom_row(const char* what, const Eigen::Matrix3f& m) {
  check_close(fmt::format("the bottom row of {} (a linear map keeps w)", what), m.row(2).transpose(), V3(0, 0, 1),
              kTol);
}

}  // namespace

TEST_CASE("A0T4 scale", "[A0T4]") {
  // tolerance 1e-4 per component
  check_close("scale_2d(2, 3) applied to (2, 1)", apply(scale_2d(2, 3), {2, 1}), V2(4, 3), kTol,
              {{V2(6, 2), "the factors are swapped: sx scales x"}, {V2(2, 1), "no scaling (the identity, the stub)"}});
  check_close("scale_2d(0.5, -1) applied to (-4, 2)", apply(scale_2d(0.5f, -1), {-4, 2}), V2(-2, -2), kTol);
  check_bottom_row("scale_2d(2, 3)", scale_2d(2, 3));
}

TEST_CASE("A0T4 reflections about the x axis and the y axis", "[A0T4]") {
  // tolerance 1e-4 per component
  const char* swapped =
      "the two reflections are swapped: 'about the x axis' means the x axis is the mirror, so x stays "
      "and y changes sign";
  check_close("reflect_about_x_axis_2d() applied to (2, 1)", apply(reflect_about_x_axis_2d(), {2, 1}), V2(2, -1), kTol,
              {{V2(-2, 1), swapped},
               {V2(-2, -1), "both signs flipped: that is a rotation by 180 degrees"},
               {V2(2, 1), "no reflection (the identity, the stub)"}});
  check_close("reflect_about_y_axis_2d() applied to (2, 1)", apply(reflect_about_y_axis_2d(), {2, 1}), V2(-2, 1), kTol,
              {{V2(2, -1), swapped},
               {V2(-2, -1), "both signs flipped: that is a rotation by 180 degrees"},
               {V2(2, 1), "no reflection (the identity, the stub)"}});
  check_bottom_row("reflect_about_x_axis_2d()", reflect_about_x_axis_2d());
  check_bottom_row("reflect_about_y_axis_2d()", reflect_about_y_axis_2d());
}

TEST_CASE("A0T4 shear in x: x' = x + a y", "[A0T4]") {
  // tolerance 1e-4 per component
  const char* in_y = "sheared in y, (x, y + a x): a belongs in row 0, column 1 (m(0, 1))";
  check_close("shear_x_2d(1) applied to (0, 1)", apply(shear_x_2d(1), {0, 1}), V2(1, 1), kTol,
              {{V2(0, 1), "nothing moved (the identity, the stub)"}});
  check_close("shear_x_2d(1) applied to (2, 1)", apply(shear_x_2d(1), {2, 1}), V2(3, 1), kTol, {{V2(2, 3), in_y}});
  check_close("shear_x_2d(0.5) applied to (1, 2)", apply(shear_x_2d(0.5f), {1, 2}), V2(2, 2), kTol,
              {{V2(1, 2.5f), in_y}});
  check_close("shear_x_2d(0.5) applied to (3, 0): the x axis stays put", apply(shear_x_2d(0.5f), {3, 0}), V2(3, 0),
              kTol, {{V2(3, 1.5f), in_y}});
  check_bottom_row("shear_x_2d(1)", shear_x_2d(1));
}

TEST_CASE("A0T4 rotation: degrees and counter-clockwise", "[A0T4]") {
  // tolerance 1e-4 per component
  struct example {
    V2 p;
    float angle;
  };
  for (const example& e :
       {example{{1, 0}, 90}, example{{2, 1}, 45}, example{{0, 3}, -30}, example{{1, 1}, 180}, example{{-2, 0.5f}, 135}})
    check_close(fmt::format("rotate_2d({}) applied to {}", e.angle, a0_check::in(e.p)), apply(rotate_2d(e.angle), e.p),
                rotated(e.p, rad(e.angle)), kTol, rotation_mistakes(e.p, e.angle));
  check_bottom_row("rotate_2d(30)", rotate_2d(30));
}

// ---------------------------------------------------------------------------------------------
// A0T5 translation and rotation about a point

TEST_CASE("A0T5 translation moves points but not directions", "[A0T5]") {
  // tolerance 1e-4 per component
  const Eigen::Matrix3f t = translate_2d(1, 2);
  check_close("translate_2d(1, 2) applied to the point (2, 1, 1)", t * V3(2, 1, 1), V3(3, 3, 1), kTol,
              {{V3(2, 1, 5), "tx and ty are in the bottom row: they belong in the last column"},
               {V3(2, 1, 1), "nothing moved (the identity, the stub)"}});
  check_close("translate_2d(-3, 0.5) applied to the point (0, 0, 1)", translate_2d(-3, 0.5f) * V3(0, 0, 1),
              V3(-3, 0.5f, 1), kTol);
  check_close("translate_2d(1, 2) applied to the direction (1, 0, 0)", t * V3(1, 0, 0), V3(1, 0, 0), kTol,
              {{V3(1, 0, 1), "tx and ty are in the bottom row: they belong in the last column"}});
}

TEST_CASE("A0T5 rotation about a point: T(c) R T(-c)", "[A0T5]") {
  // tolerance 1e-4 per component
  INFO("rotate_about_2d is built from rotate_2d (A0T4): fix the A0T4 rotation test first if it fails too");
  struct example {
    V2 c, p;
    float angle;
  };
  for (const example& e : {example{{1, 1}, {2, 1}, 90}, example{{1, 1}, {1, 1}, 90}, example{{2, -1}, {3, -1}, 180},
                           example{{-1, 2}, {1, 2}, 30}, example{{0.5f, 0.5f}, {0, 0}, -90}}) {
    const V2 expected = e.c + rotated(e.p - e.c, rad(e.angle));
    check_close(fmt::format("rotate_about_2d(c = {}, {}) applied to {}", a0_check::in(e.c), e.angle, a0_check::in(e.p)),
                apply(rotate_about_2d(e.c, e.angle), e.p), expected, kTol,
                {{rotated(e.p, rad(e.angle)), "rotated about the origin, not about c (the translations are missing)"},
                 {rotated(e.p + e.c, rad(e.angle)) - e.c, "T(-c) R T(c): the order is reversed"},
                 {rotated(e.p, rad(e.angle)) + e.c, "T(c) R without T(-c): c is not moved to the origin first"},
                 {e.c + rotated(e.p - e.c, -rad(e.angle)), "rotated clockwise (check rotate_2d, A0T4)"}});
  }
}

TEST_CASE("A0T5 the order of a composite matters: R T != T R", "[A0T5]") {
  // tolerance 1e-4 per component. Q = (1, 0); in M2 * M1 * Q, M1 acts first.
  INFO("this test multiplies your rotate_2d (A0T4) and translate_2d (A0T5)");
  const V2 q(1, 0);
  const Eigen::Matrix3f r = rotate_2d(90), t = translate_2d(1, 0);
  check_close("rotate_2d(90) * translate_2d(1, 0) applied to (1, 0): translate to (2, 0), then rotate", apply(r * t, q),
              V2(0, 2), kTol, {{V2(1, 1), "you got T * R: the matrix on the right acts first"}});
  check_close("translate_2d(1, 0) * rotate_2d(90) applied to (1, 0): rotate to (0, 1), then translate", apply(t * r, q),
              V2(1, 1), kTol, {{V2(0, 2), "you got R * T: the matrix on the right acts first"}});
}

// ---------------------------------------------------------------------------------------------
// A0T6 convolve_1d

namespace {

const std::vector<float> kLecture{1, 3, 5, 3, 7, 1, 3, 8, 6, 4};
const std::vector<float> kTent{0.25f, 0.5f, 0.25f};

}  // namespace

TEST_CASE("A0T6 the lecture's example: the filter 1/4 1/2 1/4 gives 3 at index 1", "[A0T6]") {
  // tolerance 1e-4
  const std::vector<float> out = convolve_1d(kLecture, kTent);
  REQUIRE(out.size() == kLecture.size());
  check_close("convolve_1d(lecture signal, (1/4, 1/2, 1/4))[1] = 1/4 * 1 + 1/2 * 3 + 1/4 * 5", out[1], 3.0f, kTol,
              {scalar_mistake(0.0f, "all zeros: the stub, or weights written as 1/4 (integer division, 0)"),
               scalar_mistake(12.0f, "the weights were not applied (a plain sum)")});
  check_close("the samples that do not touch the ends, out[1..8]", vec(out).segment(1, 8),
              vec({3, 4, 4.5f, 4.5f, 3, 3.75f, 6.25f, 6}), kTol);
}

TEST_CASE("A0T6 the boundary is clamp-to-edge and the length is kept", "[A0T6]") {
  // tolerance 1e-4 per sample
  const std::vector<float> out = convolve_1d(kLecture, kTent);
  check_close("convolve_1d(lecture signal, (1/4, 1/2, 1/4)), all samples", vec(out),
              vec({1.5f, 3, 4, 4.5f, 4.5f, 3, 3.75f, 6.25f, 6, 4.5f}), kTol,
              {{vec({1.25f, 3, 4, 4.5f, 4.5f, 3, 3.75f, 6.25f, 6, 3.5f}),
                "zero padding at the ends: the contract says clamp-to-edge (repeat the end samples)"},
               {vec({3, 4, 4.5f, 4.5f, 3, 3.75f, 6.25f, 6}),
                "output only where the filter fits: the contract keeps one output per input sample"}});
  // A 5-tap mean on two samples reads up to two samples past each end.
  check_close("convolve_1d((0, 10), five times 0.2): clamping reaches two samples out",
              vec(convolve_1d({0, 10}, {0.2f, 0.2f, 0.2f, 0.2f, 0.2f})), vec({4, 6}), kTol);
  check_close("convolve_1d((5), (1/4, 1/2, 1/4)): a one-sample signal", vec(convolve_1d({5}, kTent)), vec({5}), kTol);
  CHECK(convolve_1d({}, kTent).empty());
}

TEST_CASE("A0T6 the kernel is flipped: 0 0 1 delays the signal", "[A0T6]") {
  // tolerance 1e-4 per sample
  const std::vector<float> s{1, 2, 3, 4};
  check_close("convolve_1d((1, 2, 3, 4), (0, 0, 1))", vec(convolve_1d(s, {0, 0, 1})), vec({1, 1, 2, 3}), kTol,
              {{vec({2, 3, 4, 4}), "correlation: the kernel was not flipped (use signal[i - j], not signal[i + j])"}});
  check_close("convolve_1d((1, 2, 3, 4), (1, 0, 0))", vec(convolve_1d(s, {1, 0, 0})), vec({2, 3, 4, 4}), kTol,
              {{vec({1, 1, 2, 3}), "correlation: the kernel was not flipped (use signal[i - j], not signal[i + j])"}});
  check_close("convolve_1d((1, 2, 3, 4), (1)): a one-tap kernel", vec(convolve_1d(s, {1})), vec(s), kTol);
  check_close("convolve_1d((1, 2, 3, 4), (1, 2, 0))", vec(convolve_1d(s, {1, 2, 0})), vec({4, 7, 10, 12}), kTol,
              {{vec({3, 5, 8, 11}), "correlation: the kernel was not flipped (use signal[i - j], not signal[i + j])"}});
}

TEST_CASE("A0T6 an empty or even-length kernel throws std::invalid_argument", "[A0T6]") {
  CHECK_THROWS_AS(convolve_1d(kLecture, {}), std::invalid_argument);
  CHECK_THROWS_AS(convolve_1d(kLecture, {0.5f, 0.5f}), std::invalid_argument);
  CHECK_THROWS_AS(convolve_1d(kLecture, {0.25f, 0.25f, 0.25f, 0.25f}), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// A0T7 box_filter_3x3

TEST_CASE("A0T7 box filter: a single white pixel becomes a 3x3 block of 1/9", "[A0T7]") {
  // tolerance 1e-5 per pixel
  std::vector<float> img(5 * 5, 0.0f);
  img[2 * 5 + 2] = 1.0f;
  std::vector<float> expected(25, 0.0f);
  for (int y = 1; y <= 3; ++y)
    for (int x = 1; x <= 3; ++x) expected[y * 5 + x] = 1.0f / 9;
  std::vector<float> no_division(25, 0.0f);
  for (int y = 1; y <= 3; ++y)
    for (int x = 1; x <= 3; ++x) no_division[y * 5 + x] = 1.0f;
  check_image("box_filter_3x3(5 x 5 image, white pixel at (x, y) = (2, 2))", box_filter_3x3(img, 5, 5), expected, 5, 5,
              1e-5f,
              {{vec(no_division), "the sum was not divided by 9"},
               {vec(std::vector<float>(25, 0.0f)), "all black: the stub, or 1 / 9 in integer arithmetic (0)"},
               {vec(img), "the image came back unchanged"}});
}

TEST_CASE("A0T7 box filter: clamp-to-edge border", "[A0T7]") {
  // tolerance 1e-5 per pixel
  std::vector<float> flat(4 * 3, 0.8f);
  check_image("box_filter_3x3(constant 0.8 image, 4 x 3): stays 0.8, borders included", box_filter_3x3(flat, 4, 3),
              flat, 4, 3, 1e-5f);
  // A white corner pixel: clamped reads see it 4 times (dx, dy in {-1, 0}) at (0, 0).
  std::vector<float> corner(4 * 4, 0.0f);
  corner[0] = 1.0f;
  const std::vector<float> out = box_filter_3x3(corner, 4, 4);
  REQUIRE(out.size() == corner.size());
  check_close("box_filter_3x3(4 x 4, white pixel at (0, 0)) at (0, 0)", out[0], 4.0f / 9, 1e-5f,
              {scalar_mistake(1.0f / 9, "zero padding: the contract says clamp-to-edge (replicate the border)"),
               scalar_mistake(1.0f / 4, "divided by the number of pixels inside the image, not by 9")});
  check_close("... at (1, 0), (0, 1) and (1, 1)", Eigen::Vector3f(out[1], out[4], out[5]), V3(2, 2, 1) / 9.0f, 1e-5f,
              {{V3(1, 1, 1) / 9.0f, "zero padding: the contract says clamp-to-edge (replicate the border)"}});
  check_close("box_filter_3x3(1 x 1 image (0.3))", vec(box_filter_3x3({0.3f}, 1, 1)), vec({0.3f}), 1e-5f);
}

TEST_CASE("A0T7 box filter: matches OpenCV's blur with BORDER_REPLICATE on a random image", "[A0T7]") {
  // tolerance 1e-5 per pixel; 17 x 11 so that swapped width and height show
  constexpr int w = 17, h = 11;
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  cv::Mat_<float> img(h, w);
  for (float& v : img) v = u(rng);
  cv::Mat_<float> expected;
  cv::blur(img, expected, cv::Size(3, 3), cv::Point(-1, -1), cv::BORDER_REPLICATE);
  const std::vector<float> in(img.begin(), img.end());
  const std::vector<float> got = box_filter_3x3(in, w, h);
  REQUIRE(got.size() == in.size());
  int wrong = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (!(std::abs(got[y * w + x] - expected(y, x)) <= 1e-5f) && ++wrong <= 5)
        FAIL_CHECK(
            fmt::format("pixel (x, y) = ({}, {}): expected {:.6f}, got {:.6f}", x, y, expected(y, x), got[y * w + x]));
  INFO(wrong << " of " << w * h << " pixels differ (the first five are shown). Pixel (x, y) is at index y * width + x; "
             << "blurring in place (reading pixels already blurred) also shows up here");
  CHECK(wrong == 0);
}

TEST_CASE("A0T7 box filter: a size that does not match throws std::invalid_argument", "[A0T7]") {
  CHECK_THROWS_AS(box_filter_3x3(std::vector<float>(10, 0.0f), 4, 3), std::invalid_argument);
  CHECK_THROWS_AS(box_filter_3x3({}, 0, 0), std::invalid_argument);
  CHECK_THROWS_AS(box_filter_3x3(std::vector<float>(6, 0.0f), -2, -3), std::invalid_argument);
}
