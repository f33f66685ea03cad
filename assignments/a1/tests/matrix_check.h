#pragma once

// Helpers shared by the A1 public tests: comparing 4x4 matrices with a stated tolerance and
// printing them so that a failure shows what was expected and what came.

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace a1_test {

// Matrix entries are compared with a relative tolerance of 1e-4: an entry passes when
// |yours - expected| <= 1e-4 * max(1, |expected|) (so entries near 0 get an absolute 1e-4).
constexpr double kRelativeTolerance = 1e-4;

inline bool entry_close(double actual, double expected, double tolerance = kRelativeTolerance) {
  return std::abs(actual - expected) <= tolerance * std::max(1.0, std::abs(expected));
}

inline bool matrices_close(const Eigen::Matrix4f& actual, const Eigen::Matrix4f& expected,
                           double tolerance = kRelativeTolerance) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (!(entry_close(actual(i, j), expected(i, j), tolerance))) return false;  // also false for NaN
  return true;
}

inline std::string show(const Eigen::MatrixXf& m) {
  std::ostringstream out;
  // Entries below 1e-6 are printed as 0 (cos 90 degrees is 6e-17 in floating point).
  const Eigen::MatrixXf shown = m.unaryExpr([](float v) { return std::abs(v) < 1e-6f ? 0.0f : v; });
  out << shown.format(Eigen::IOFormat(6, 0, ", ", "\n", "    | ", " |"));
  return out.str();
}

inline std::string show_vector(const Eigen::VectorXf& v) {
  std::ostringstream out;
  out << "(" << v.transpose().format(Eigen::IOFormat(6, Eigen::DontAlignCols, ", ", "", "", "")) << ")";
  return out.str();
}

// "yours / expected" block for a failure message, with the entries that differ listed.
inline std::string compare(const Eigen::Matrix4f& actual, const Eigen::Matrix4f& expected) {
  std::ostringstream out;
  out << "  yours:\n" << show(actual) << "\n  expected:\n" << show(expected) << "\n";
  if (!actual.allFinite())
    out << "  Your matrix has NaN or infinite entries (a division by zero?\n"
           "  1 / 2 is 0 in C++: write 0.5f).\n";
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (!entry_close(actual(i, j), expected(i, j)))
        out << "  entry (" << i << ", " << j << "): yours " << actual(i, j) << ", expected " << expected(i, j) << "\n";
  return out.str();
}

// M * (p, 1), without the divide.
inline Eigen::Vector4f apply(const Eigen::Matrix4f& m, const Eigen::Vector3f& p) {
  return m * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
}

// M * (p, 1) after the perspective divide by w.
inline Eigen::Vector3f apply_and_divide(const Eigen::Matrix4f& m, const Eigen::Vector3f& p) {
  const Eigen::Vector4f h = apply(m, p);
  return h.head<3>() / h.w();
}

// The rotation about z by `degrees`, as written in the handout (the expected value of A1T1).
inline Eigen::Matrix4f rotation_z(double degrees) {
  const double a = degrees * M_PI / 180.0;
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(0, 0) = float(std::cos(a));
  m(0, 1) = float(-std::sin(a));
  m(1, 0) = float(std::sin(a));
  m(1, 1) = float(std::cos(a));
  return m;
}

inline Eigen::Matrix4f translation(const Eigen::Vector3f& t) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 1>(0, 3) = t;
  return m;
}

// Names the classic mistakes for a rotation that should be R_z(degrees): degrees given to
// std::cos / std::sin, the wrong sign of sin (clockwise), the untouched stub. Empty when none fits.
inline std::string diagnose_rotation_z(const Eigen::Matrix4f& actual, double degrees) {
  std::ostringstream out;
  const double as_radians = degrees * 180.0 / M_PI;  // the angle in degrees that `degrees` radians is
  const bool identity_expected = matrices_close(rotation_z(degrees), Eigen::Matrix4f::Identity());
  if (matrices_close(actual, Eigen::Matrix4f::Identity()) && !identity_expected)
    out << "  Your matrix is the identity: is this still the stub?\n";
  else if (matrices_close(actual, rotation_z(as_radians)))
    out << "  Mistake: degrees passed to std::cos / std::sin. Your matrix\n"
        << "  rotates by " << degrees << " RADIANS, i.e. " << as_radians << " degrees.\n"
        << "  Convert first: radians = degrees * pi / 180.\n";
  else if (matrices_close(actual, rotation_z(-degrees)))
    out << "  Mistake: rotated clockwise. Your matrix rotates by " << -degrees << " degrees:\n"
        << "  the sin entries have swapped signs (R(0,1) = -sin a, R(1,0) = +sin a).\n";
  else if (matrices_close(actual, rotation_z(-as_radians)))
    out << "  Mistakes: degrees passed to std::cos / std::sin AND rotated clockwise\n"
        << "  (sign of sin): your matrix rotates by " << -degrees << " radians.\n";
  else if (!((actual.row(2) - Eigen::RowVector4f(0, 0, 1, 0)).cwiseAbs().maxCoeff() <= kRelativeTolerance) ||
           !((actual.col(2) - Eigen::Vector4f(0, 0, 1, 0)).cwiseAbs().maxCoeff() <= kRelativeTolerance))
    out << "  A rotation about z leaves z alone: row 2 and column 2 must be\n"
        << "  (0, 0, 1, 0).\n";
  return out.str();
}

}  // namespace a1_test
