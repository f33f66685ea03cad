// A1T4 (optional): get_view_matrix(eye, gaze, up), the lecture's camera transform R_view * T_view.
// Matrix entries: relative tolerance 1e-4 (matrix_check.h); mapped points 1e-4.
#include <catch2/catch.hpp>
#include <sstream>
#include <stdexcept>

#include "a1.h"
#include "matrix_check.h"

using namespace a1_test;

namespace {

// Names the classic mistakes for a view matrix that should equal `expected` (= R * T, T = translation by -eye).
std::string diagnose_view(const Eigen::Matrix4f& actual, const Eigen::Matrix4f& expected, const Eigen::Vector3f& eye) {
  std::ostringstream out;
  if (!actual.allFinite()) return "  Your matrix has NaN or infinite entries.\n";
  if (matrices_close(actual, Eigen::Matrix4f::Identity()))
    return "  Your matrix is the identity: is this still the stub?\n";
  const Eigen::Matrix4f rotation = expected * translation(eye);  // R alone
  if (matrices_close(actual, translation(-eye) * rotation))
    out << "  Mistake: the order. Your matrix is T_view * R_view (rotate, then\n"
           "  translate). The camera transform moves the eye to the origin first:\n"
           "  M_view = R_view * T_view.\n";
  else if (matrices_close(actual, rotation.transpose() * translation(-eye)))
    out << "  Mistake: R_view is transposed. The matrix with the columns g x t, t,\n"
           "  -g is the INVERSE rotation (it takes -z to g); R_view is its\n"
           "  transpose, with those vectors as rows.\n";
  else if (matrices_close(actual, rotation))
    out << "  Your matrix has the right rotation but no translation: T_view moves\n"
           "  the eye to the origin.\n";
  return out.str();
}

void check_view(const Eigen::Vector3f& eye, const Eigen::Vector3f& gaze, const Eigen::Vector3f& up,
                const Eigen::Matrix4f& expected) {
  const Eigen::Matrix4f yours = get_view_matrix(eye, gaze, up);
  INFO("get_view_matrix(eye " << show_vector(eye) << ", gaze " << show_vector(gaze) << ",\n"
                              << "                up " << show_vector(up) << ")\n"
                              << compare(yours, expected) << diagnose_view(yours, expected, eye));
  CHECK(matrices_close(yours, expected));
}

}  // namespace

TEST_CASE("A1T4 gaze -z and up +y give the translation by -eye", "[A1T4]") {
  // The course's own view matrix (framework/camera.h) is this special case.
  for (const Eigen::Vector3f& eye : {Eigen::Vector3f(0, 0, 5), Eigen::Vector3f(1, -2, 3)})
    check_view(eye, {0, 0, -1}, {0, 1, 0}, translation(-eye));
}

TEST_CASE("A1T4 maps the eye to the origin and the gaze to -z", "[A1T4]") {
  // A camera at (1, 2, 3) looking along +x with +y up: g = +x, t = +y, g x t = +z, so
  // R_view has the rows g x t = (0, 0, 1), t = (0, 1, 0), -g = (-1, 0, 0).
  Eigen::Matrix4f rotation;
  // clang-format off
  rotation << 0, 0, 1, 0,
              0, 1, 0, 0,
              -1, 0, 0, 0,
              0, 0, 0, 1;
  // clang-format on
  const Eigen::Vector3f eye(1, 2, 3);
  check_view(eye, {1, 0, 0}, {0, 1, 0}, rotation * translation(-eye));

  // A tilted camera: at (4, -1, 2) looking at the origin; the gaze need not have length 1.
  const Eigen::Vector3f eye2(4, -1, 2), gaze2(-4, 1, -2), up2(0, 0, 1);
  const Eigen::Matrix4f m = get_view_matrix(eye2, gaze2, up2);
  struct probe {
    Eigen::Vector3f world, view;
    const char* what;
  };
  const Eigen::Vector3f g = gaze2.normalized();
  const probe probes[] = {
      {eye2, {0, 0, 0}, "the eye goes to the origin"},
      {eye2 + 3 * g, {0, 0, -3}, "3 units along the gaze go to (0, 0, -3)"},
      {{0, 0, 0}, {0, 0, -gaze2.norm()}, "the point looked at goes onto the -z axis"},
  };
  for (const probe& p : probes) {
    const Eigen::Vector3f yours = apply(m, p.world).head<3>();
    INFO("get_view_matrix(eye " << show_vector(eye2) << ", gaze " << show_vector(gaze2) << ",\n"
                                << "                up " << show_vector(up2) << "): " << p.what << "\n  "
                                << show_vector(p.world) << " should map to " << show_vector(p.view) << ",\n  yours "
                                << show_vector(yours));
    CHECK((yours - p.view).cwiseAbs().maxCoeff() <= 1e-4f);
  }
  // Up (world +z) must end up in the upper half of the image: positive view-space y.
  const Eigen::Vector3f up_image = apply(m, eye2 + Eigen::Vector3f(0, 0, 1)).head<3>();
  INFO("A step up (world +z) from the eye must have view-space y > 0 and x = 0;\n"
       << "  yours " << show_vector(up_image));
  CHECK(up_image.y() > 0);
  CHECK(std::abs(up_image.x()) <= 1e-4f);
}

TEST_CASE("A1T4 up need not be perpendicular to the gaze", "[A1T4]") {
  // Only the part of up perpendicular to the gaze counts: (0, 1, 1) with gaze -z acts like (0, 1, 0),
  // and (1, 1, 0) with gaze +x acts like (0, 1, 0); the length of up does not matter either.
  const Eigen::Vector3f eye(0, 0, 5);
  check_view(eye, {0, 0, -1}, {0, 1, 1}, translation(-eye));
  check_view(eye, {0, 0, -2}, {0, 3, 0}, translation(-eye));
  Eigen::Matrix4f looking_along_x;
  // clang-format off
  looking_along_x << 0, 0, 1, 0,
                     0, 1, 0, 0,
                     -1, 0, 0, 0,
                     0, 0, 0, 1;
  // clang-format on
  check_view(eye, {1, 0, 0}, {1, 1, 0}, looking_along_x * translation(-eye));
}

TEST_CASE("A1T4 a zero gaze or an up parallel to the gaze throws std::invalid_argument", "[A1T4]") {
  {
    INFO("get_view_matrix(eye, (0, 0, 0), (0, 1, 0)): a zero gaze has no direction");
    CHECK_THROWS_AS(get_view_matrix({0, 0, 5}, {0, 0, 0}, {0, 1, 0}), std::invalid_argument);
  }
  {
    INFO(
        "get_view_matrix(eye, (0, 0, -1), (0, 0, 2)): an up parallel to the gaze\n"
        "leaves no up direction");
    CHECK_THROWS_AS(get_view_matrix({0, 0, 5}, {0, 0, -1}, {0, 0, 2}), std::invalid_argument);
  }
}
