// A1T3 (bonus): get_rotation(axis, angle), Rodrigues' rotation by angle degrees about axis.
// Matrix entries: relative tolerance 1e-4 (matrix_check.h).
#include <catch2/catch.hpp>
#include <sstream>
#include <stdexcept>

#include "a1.h"
#include "matrix_check.h"

using namespace a1_test;

namespace {

// Names the classic mistakes for a rotation matrix that should equal `expected`.
std::string diagnose_rotation(const Eigen::Matrix4f& actual, const Eigen::Matrix4f& expected) {
  std::ostringstream out;
  if (!actual.allFinite()) return "  Your matrix has NaN or infinite entries.\n";
  if (matrices_close(actual, Eigen::Matrix4f::Identity()))
    return "  Your matrix is the identity: is this still the stub?\n";
  const Eigen::Matrix3f r = actual.block<3, 3>(0, 0);
  const float orthogonality = (r.transpose() * r - Eigen::Matrix3f::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality > 1e-3f)
    out << "  Your 3x3 block is not a rotation: R^T R differs from I by up to " << orthogonality << "\n"
        << "  and its determinant is " << r.determinant() << ". The likely mistake: the axis is not\n"
        << "  normalised. Rodrigues' formula needs the unit axis n = axis / |axis|.\n";
  else if (matrices_close(actual, expected.transpose()))
    out << "  Mistake: rotated the wrong way. Your matrix is the transpose of the\n"
           "  expected one, the rotation by -angle: check the sign of sin(a) N and\n"
           "  the signs inside N (N v must equal n x v).\n";
  if ((actual.row(3) - Eigen::RowVector4f(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-4f ||
      (actual.col(3) - Eigen::Vector4f(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-4f)
    out << "  Row 3 and column 3 must be (0, 0, 0, 1): the rotation goes into the\n"
           "  upper-left 3x3 block.\n";
  return out.str();
}

void check_rotation(const Eigen::Vector3f& axis, float degrees, const Eigen::Matrix4f& expected) {
  const Eigen::Matrix4f yours = get_rotation(axis, degrees);
  INFO("get_rotation(" << show_vector(axis) << ", " << degrees << ")\n"
                       << compare(yours, expected) << diagnose_rotation(yours, expected));
  CHECK(matrices_close(yours, expected));
}

Eigen::Matrix4f from_3x3(const Eigen::Matrix3f& r) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) = r;
  return m;
}

}  // namespace

TEST_CASE("A1T3 about the z axis equals the model matrix", "[A1T3]") {
  // get_rotation({0, 0, 1}, a) is the rotation of A1T1 (written out here, not your get_model_matrix).
  for (float degrees : {30.0f, -75.0f, 400.0f}) {
    const Eigen::Matrix4f yours = get_rotation({0, 0, 1}, degrees);
    INFO("get_rotation((0, 0, 1), " << degrees << ") should equal R_z(" << degrees << ")\n"
                                    << compare(yours, rotation_z(degrees)) << diagnose_rotation_z(yours, degrees)
                                    << diagnose_rotation(yours, rotation_z(degrees)));
    CHECK(matrices_close(yours, rotation_z(degrees)));
  }
}

TEST_CASE("A1T3 90 degrees about x maps y to z and about y maps z to x", "[A1T3]") {
  Eigen::Matrix3f about_x, about_y;
  // clang-format off
  about_x << 1, 0, 0,   // x stays
             0, 0, -1,  // y -> z, z -> -y
             0, 1, 0;
  about_y << 0, 0, 1,   // z -> x, x -> -z
             0, 1, 0,   // y stays
             -1, 0, 0;
  // clang-format on
  check_rotation({1, 0, 0}, 90, from_3x3(about_x));
  check_rotation({0, 1, 0}, 90, from_3x3(about_y));
  const Eigen::Vector4f y_image = apply(get_rotation({1, 0, 0}, 90), {0, 1, 0});
  INFO("get_rotation((1, 0, 0), 90) applied to (0, 1, 0):\n  expected (0, 0, 1, 1), yours " << show_vector(y_image));
  CHECK((y_image - Eigen::Vector4f(0, 0, 1, 1)).norm() < 1e-4f);
}

TEST_CASE("A1T3 the axis need not have length 1", "[A1T3]") {
  // (0, 0, 5) is the z axis.
  check_rotation({0, 0, 5}, 90, rotation_z(90));
  // 120 degrees about the diagonal (1, 1, 1) (here given as (2, 2, 2)) cycles the axes: x -> y -> z -> x.
  Eigen::Matrix3f cycle;
  // clang-format off
  cycle << 0, 0, 1,
           1, 0, 0,
           0, 1, 0;
  // clang-format on
  check_rotation({2, 2, 2}, 120, from_3x3(cycle));
  // The axis (3, 4, 0) / 5 and its opposite: rotating by a about -n is rotating by -a about n.
  const Eigen::Matrix4f forward = get_rotation({3, 4, 0}, 50), backward = get_rotation({-0.6f, -0.8f, 0}, -50);
  INFO("get_rotation((3, 4, 0), 50) must equal get_rotation((-0.6, -0.8, 0), -50)\n" << compare(forward, backward));
  CHECK(matrices_close(forward, backward));
}

TEST_CASE("A1T3 a zero axis throws std::invalid_argument", "[A1T3]") {
  INFO(
      "get_rotation((0, 0, 0), 30): a zero axis has no direction, so the\n"
      "contract asks for throw std::invalid_argument(\"...\"). Dividing by its\n"
      "length 0 would give NaN entries instead.");
  CHECK_THROWS_AS(get_rotation({0, 0, 0}, 30), std::invalid_argument);
}
