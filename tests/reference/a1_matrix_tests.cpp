// The reference A1 matrices against values computed by hand (docs/students/conventions.md: right-handed,
// camera looking down -z, n = -zNear, f = -zFar, NDC z = +1 at near and -1 at far).
#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

#include "a1.h"
#include "camera.h"

namespace {

Eigen::Vector4f apply(const Eigen::Matrix4f& m, const Eigen::Vector3f& p) { return m * p.homogeneous(); }

Eigen::Vector3f to_ndc(const Eigen::Matrix4f& m, const Eigen::Vector3f& p) {
  const Eigen::Vector4f c = apply(m, p);
  return c.head<3>() / c.w();
}

void check_near(const Eigen::Vector3f& got, const Eigen::Vector3f& expected, float tol, const char* what) {
  INFO(what << ": expected (" << expected.transpose() << "), got (" << got.transpose() << ")");
  CHECK((got - expected).norm() <= tol);
}

void check_matrix_near(const Eigen::Matrix4f& got, const Eigen::Matrix4f& expected, float tol, const char* what) {
  INFO(what << ":\nexpected\n" << expected << "\ngot\n" << got);
  CHECK((got - expected).cwiseAbs().maxCoeff() <= tol);
}

const double t_45 = 0.1 * std::tan(22.5 * M_PI / 180);  // top of the near plane for fov 45, zNear 0.1

}  // namespace

TEST_CASE("A1T1 reference: get_model_matrix(90) turns x into y", "[a1][reference]") {
  // A rotation about +z by +90 degrees (counter-clockwise seen from +z): (1,0,0) -> (0,1,0),
  // (0,1,0) -> (-1,0,0). The angle is in degrees: cos(90 radians) would give (-0.45, 0.89, 0).
  const Eigen::Matrix4f m = get_model_matrix(90);
  check_near(apply(m, {1, 0, 0}).head<3>(), {0, 1, 0}, 1e-6f, "R(90) (1, 0, 0)");
  check_near(apply(m, {0, 1, 0}).head<3>(), {-1, 0, 0}, 1e-6f, "R(90) (0, 1, 0)");
  check_near(apply(m, {0, 0, 1}).head<3>(), {0, 0, 1}, 1e-6f, "R(90) (0, 0, 1): z is the axis");
  CHECK(apply(m, {1, 2, 3}).w() == 1.0f);
  check_matrix_near(get_model_matrix(0), Eigen::Matrix4f::Identity(), 0, "get_model_matrix(0)");
}

TEST_CASE("A1T2 reference: get_projection_matrix(45, 1, 0.1, 50) on hand-computed points", "[a1][reference]") {
  const Eigen::Matrix4f p = get_projection_matrix(45, 1, 0.1f, 50);
  SECTION("the near plane's top-right corner (t, t, -0.1), t = 0.1 tan(22.5 deg), goes to NDC (1, 1, 1)") {
    check_near(to_ndc(p, Eigen::Vector3f(t_45, t_45, -0.1f)), {1, 1, 1}, 1e-5f, "near corner");
    check_near(to_ndc(p, Eigen::Vector3f(-t_45, -t_45, -0.1f)), {-1, -1, 1}, 1e-5f, "near bottom-left");
  }
  SECTION("the far plane's corner (500 t, 500 t, -50) goes to NDC (1, 1, -1); the far centre to z = -1") {
    check_near(to_ndc(p, Eigen::Vector3f(500 * t_45, 500 * t_45, -50)), {1, 1, -1}, 1e-4f, "far corner");
    check_near(to_ndc(p, Eigen::Vector3f(0, 0, -50)), {0, 0, -1}, 1e-5f, "far centre");
  }
  SECTION("a point at view z = -2 on the axis: NDC z by hand") {
    // NDC z = (n + f) / (n - f) - 2 n f / ((n - f) z) with n = -0.1, f = -50, z = -2:
    //       = -50.1 / 49.9 - 10 / (49.9 * -2) = -1.0040080 + 0.1002004 = -0.9038076.
    check_near(to_ndc(p, Eigen::Vector3f(0, 0, -2)), {0, 0, -0.9038076f}, 1e-5f, "(0, 0, -2)");
    INFO("clip w is the view-space z (the lecture's last row 0 0 1 0): -2, negative in front of the camera");
    CHECK(apply(p, {0, 0, -2}).w() == Approx(-2));
  }
  SECTION("nearer points get larger NDC z (near is +1), so the depth (1 - z) / 2 is smaller") {
    CHECK(to_ndc(p, Eigen::Vector3f(0, 0, -1)).z() > to_ndc(p, Eigen::Vector3f(0, 0, -10)).z());
  }
  SECTION("the image is not flipped: +x in view lands right of centre, +y above") {
    // Putting the positive zNear into the lecture's matrix as n flips x and y (the course's
    // "upside-down triangle", a 180-degree rotation of the image).
    const Eigen::Vector3f right = to_ndc(p, Eigen::Vector3f(0.5f, 0, -2));
    const Eigen::Vector3f up = to_ndc(p, Eigen::Vector3f(0, 0.5f, -2));
    INFO("(0.5, 0, -2) -> NDC x = " << right.x() << "; (0, 0.5, -2) -> NDC y = " << up.y());
    CHECK(right.x() == Approx(0.5 / 2 / std::tan(22.5 * M_PI / 180)).epsilon(1e-5));
    CHECK(up.y() == Approx(0.5 / 2 / std::tan(22.5 * M_PI / 180)).epsilon(1e-5));
  }
  SECTION("the aspect ratio widens x: with aspect 2 the corner is (2t, t, -0.1)") {
    const Eigen::Matrix4f wide = get_projection_matrix(45, 2, 0.1f, 50);
    check_near(to_ndc(wide, Eigen::Vector3f(2 * t_45, t_45, -0.1f)), {1, 1, 1}, 1e-5f, "aspect 2 corner");
  }
  SECTION("invalid arguments throw, naming the argument") {
    CHECK_THROWS_WITH(get_projection_matrix(45, 1, -0.1f, 50), Catch::Contains("zNear"));
    CHECK_THROWS_AS(get_projection_matrix(0, 1, 0.1f, 50), std::invalid_argument);
    CHECK_THROWS_AS(get_projection_matrix(45, 0, 0.1f, 50), std::invalid_argument);
    CHECK_THROWS_AS(get_projection_matrix(45, 1, 5, 1), std::invalid_argument);
  }
}

TEST_CASE("A1T3 reference: get_rotation about z is get_model_matrix", "[a1][reference]") {
  for (float a : {0.0f, 30.0f, 90.0f, -45.0f, 200.0f}) {
    INFO("angle " << a);
    check_matrix_near(get_rotation({0, 0, 1}, a), get_model_matrix(a), 1e-6f, "get_rotation(z, a)");
  }
}

TEST_CASE("A1T3 reference: get_rotation normalises the axis and rejects the zero axis", "[a1][reference]") {
  // Rodrigues' formula needs a unit axis: using (0, 0, 5) unnormalised scales the n n^T and
  // cross-product terms and gives a matrix that is not a rotation.
  check_matrix_near(get_rotation({0, 0, 5}, 37), get_rotation({0, 0, 1}, 37), 1e-6f, "axis (0,0,5) vs (0,0,1)");
  const Eigen::Vector3f axis(1, 2, 3);
  check_matrix_near(get_rotation(axis, 70), get_rotation(axis.normalized(), 70), 1e-6f, "axis (1,2,3) vs unit");
  const Eigen::Matrix3f r = get_rotation(axis, 70).block<3, 3>(0, 0);
  INFO("R R^T must be the identity:\n" << r * r.transpose());
  CHECK((r * r.transpose() - Eigen::Matrix3f::Identity()).cwiseAbs().maxCoeff() <= 1e-5f);
  check_near(r * axis, axis, 1e-5f, "the axis is fixed");
  // Right-handed: +90 degrees about x takes y to z.
  check_near(apply(get_rotation({1, 0, 0}, 90), {0, 1, 0}).head<3>(), {0, 0, 1}, 1e-6f, "R_x(90) (0, 1, 0)");
  CHECK_THROWS_AS(get_rotation({0, 0, 0}, 30), std::invalid_argument);
  CHECK_THROWS_WITH(get_rotation({0, 0, 0}, 30), Catch::Contains("zero"));
}

TEST_CASE("A1T4 reference: get_view_matrix with gaze -z and up +y is the course's translation", "[a1][reference]") {
  const Eigen::Vector3f eye(0, 0, 5);
  check_matrix_near(get_view_matrix(eye, {0, 0, -1}, {0, 1, 0}), get_view_matrix(eye), 1e-6f, "look down -z");
  check_matrix_near(get_view_matrix({1, -2, 3}, {0, 0, -7}, {0, 3, 0}), get_view_matrix(Eigen::Vector3f(1, -2, 3)),
                    1e-6f, "unnormalised gaze and up");
}

TEST_CASE("A1T4 reference: a general camera maps the eye to the origin and the gaze to -z", "[a1][reference]") {
  const Eigen::Vector3f eye(1, 2, 3), gaze(1, -1, -2), up(0, 1, 0.2f);
  const Eigen::Matrix4f v = get_view_matrix(eye, gaze, up);
  check_near(apply(v, eye).head<3>(), {0, 0, 0}, 1e-5f, "eye");
  check_near(apply(v, eye + gaze).head<3>(), {0, 0, -gaze.norm()}, 1e-5f, "eye + gaze");
  // The up vector, made perpendicular to the gaze, becomes +y.
  const Eigen::Vector3f g = gaze.normalized();
  const Eigen::Vector3f up_perp = (up - up.dot(g) * g).normalized();
  check_near(apply(v, eye + up_perp).head<3>(), {0, 1, 0}, 1e-5f, "eye + up (perpendicular part)");
  // Right-handed: gaze x up points to +x (to the right of the image).
  check_near(apply(v, eye + g.cross(up_perp)).head<3>(), {1, 0, 0}, 1e-5f, "eye + gaze x up");
  CHECK(v.block<3, 3>(0, 0).determinant() == Approx(1).epsilon(1e-5));
  CHECK_THROWS_AS(get_view_matrix(eye, {0, 0, 0}, up), std::invalid_argument);
  CHECK_THROWS_AS(get_view_matrix(eye, {0, 1, 0}, {0, 2, 0}), std::invalid_argument);  // up parallel to gaze
}
