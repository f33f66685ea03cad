// A1T1: get_model_matrix(rotation_angle), the rotation about z by rotation_angle degrees.
// Matrix entries: relative tolerance 1e-4 (matrix_check.h).
#include <catch2/catch.hpp>

#include "a1.h"
#include "matrix_check.h"

using namespace a1_test;

namespace {

// Checks get_model_matrix(degrees) against R_z(degrees) and explains a mismatch.
void check_model_matrix(double degrees) {
  const Eigen::Matrix4f yours = get_model_matrix(float(degrees));
  const Eigen::Matrix4f expected = rotation_z(degrees);
  INFO("get_model_matrix(" << degrees << ") should rotate by " << degrees << " degrees\n"
                           << "counter-clockwise about z.\n"
                           << compare(yours, expected) << diagnose_rotation_z(yours, degrees));
  CHECK(matrices_close(yours, expected));
}

}  // namespace

TEST_CASE("A1T1 rotation by 90 degrees maps x to y and y to -x", "[A1T1]") {
  const Eigen::Matrix4f m = get_model_matrix(90);
  const Eigen::Vector4f x = apply(m, {1, 0, 0}), y = apply(m, {0, 1, 0}), z = apply(m, {0, 0, 1});
  INFO("A counter-clockwise quarter turn about z (seen from +z) takes\n"
       << "+x to +y and +y to -x; z stays.\n"
       << "  yours: x -> " << show_vector(x.head<3>()) << ", y -> " << show_vector(y.head<3>()) << ",\n"
       << "         z -> " << show_vector(z.head<3>()) << "\n"
       << diagnose_rotation_z(m, 90));
  CHECK((x.head<3>() - Eigen::Vector3f(0, 1, 0)).norm() < 1e-4f);
  CHECK((y.head<3>() - Eigen::Vector3f(-1, 0, 0)).norm() < 1e-4f);
  CHECK((z.head<3>() - Eigen::Vector3f(0, 0, 1)).norm() < 1e-4f);
  check_model_matrix(90);
}

TEST_CASE("A1T1 matrix for 20 and 45 and 135 degrees", "[A1T1]") {
  // 20 degrees is what `a1 -r 20` draws.
  for (double degrees : {20.0, 45.0, 135.0}) check_model_matrix(degrees);
}

TEST_CASE("A1T1 negative angles and angles beyond 360 degrees", "[A1T1]") {
  // Any angle is valid: -30 turns clockwise, 380 is one full turn plus 20.
  for (double degrees : {-30.0, -90.0, -200.0, 380.0, 450.0, 765.0}) check_model_matrix(degrees);
  const Eigen::Matrix4f once = get_model_matrix(20), again = get_model_matrix(380);
  INFO("get_model_matrix(380) must equal get_model_matrix(20): 380 = 360 + 20.\n" << compare(again, once));
  CHECK(matrices_close(again, once));
}
