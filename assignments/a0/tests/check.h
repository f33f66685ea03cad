#pragma once

// Helpers for A0's public tests: compare numbers and name the classic mistake a wrong answer
// matches. Every failure says what was asked, what was expected and what came.

#include <fmt/format.h>

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

namespace a0_check {

// A wrong answer some classic mistake produces, and the name of that mistake.
struct mistake {
  Eigen::VectorXf value;
  std::string name;
};

inline std::string str(const Eigen::VectorXf& v) {
  std::string s = "(";
  for (int i = 0; i < v.size(); ++i) s += fmt::format("{}{:.4f}", i ? ", " : "", v[i]);
  return s + ")";
}

// Inputs, compactly: (1, 0.5).
inline std::string in(const Eigen::VectorXf& v) {
  std::string s = "(";
  for (int i = 0; i < v.size(); ++i) s += fmt::format("{}{:g}", i ? ", " : "", v[i]);
  return s + ")";
}

inline Eigen::VectorXf vec(const std::vector<float>& v) {
  return Eigen::Map<const Eigen::VectorXf>(v.data(), Eigen::Index(v.size()));
}

inline bool close(const Eigen::VectorXf& a, const Eigen::VectorXf& b, float tol) {
  return a.size() == b.size() && a.allFinite() && (a.size() == 0 || (a - b).cwiseAbs().maxCoeff() <= tol);
}

// Passes when every component of got is within tol of expected; otherwise fails with both values
// and the name of each listed mistake that got matches.
inline void check_close(const std::string& what, const Eigen::VectorXf& got, const Eigen::VectorXf& expected, float tol,
                        const std::vector<mistake>& mistakes = {}) {
  if (close(got, expected, tol)) {
    SUCCEED(what);
    return;
  }
  std::string msg;
  if (got.size() != expected.size())
    msg = fmt::format("{}:\n  expected {} values {}\n  got      {} values {}", what, expected.size(), str(expected),
                      got.size(), str(got));
  else
    msg = fmt::format("{}:\n  expected {}\n  got      {}\n  (tolerance {:g} per component)", what, str(expected),
                      str(got), tol);
  if (!got.allFinite()) msg += "\n  the result has NaN or infinite components";
  for (const mistake& m : mistakes)
    if (close(got, m.value, tol)) msg += "\n  this is what you get from a classic mistake: " + m.name;
  FAIL_CHECK(msg);
}

inline void check_close(const std::string& what, float got, float expected, float tol,
                        const std::vector<mistake>& mistakes = {}) {
  check_close(what, Eigen::VectorXf::Constant(1, got), Eigen::VectorXf::Constant(1, expected), tol, mistakes);
}

// A width x height image (row by row, pixel (x, y) at y * width + x) as rows of numbers.
inline std::string grid(const std::vector<float>& img, int width, int height) {
  std::string s;
  for (int y = 0; y < height; ++y) {
    s += "\n   ";
    for (int x = 0; x < width; ++x) s += fmt::format(" {:7.4f}", img[size_t(y) * width + x]);
  }
  return s;
}

// check_close for small images: prints expected and got as grids, row 0 first.
inline void check_image(const std::string& what, const std::vector<float>& got, const std::vector<float>& expected,
                        int width, int height, float tol, const std::vector<mistake>& mistakes = {}) {
  if (close(vec(got), vec(expected), tol)) {
    SUCCEED(what);
    return;
  }
  std::string msg = fmt::format("{}:\n  expected (row y = 0 first){}", what, grid(expected, width, height));
  if (got.size() == expected.size())
    msg += fmt::format("\n  got{}\n  (tolerance {:g} per pixel)", grid(got, width, height), tol);
  else
    msg += fmt::format("\n  got {} pixels for a {} x {} image", got.size(), width, height);
  for (const mistake& m : mistakes)
    if (close(vec(got), m.value, tol)) msg += "\n  this is what you get from a classic mistake: " + m.name;
  FAIL_CHECK(msg);
}

inline mistake scalar_mistake(float value, std::string name) { return {Eigen::VectorXf::Constant(1, value), name}; }

// The 3x3 matrix as a 9-vector, row by row, so check_close can compare matrices.
inline Eigen::VectorXf rows(const Eigen::Matrix3f& m) {
  Eigen::VectorXf v(9);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) v[3 * r + c] = m(r, c);
  return v;
}

}  // namespace a0_check
