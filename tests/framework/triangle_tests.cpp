// Triangle (framework/course/triangle.h): validated setters and toVector4 with the real w.
#include <catch2/catch.hpp>
#include <limits>
#include <stdexcept>

#include "triangle.h"

namespace {
const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();
}  // namespace

TEST_CASE("Triangle setters reject a vertex index other than 0, 1, 2", "[triangle]") {
  Triangle t;
  CHECK_THROWS_AS(t.setVertex(3, {0, 0, 0}), std::invalid_argument);
  CHECK_THROWS_AS(t.setVertex(-1, {0, 0, 0}), std::invalid_argument);
  CHECK_THROWS_WITH(t.setVertex(3, {0, 0, 0}), Catch::Contains("setVertex") && Catch::Contains("index 3"));
  CHECK_THROWS_WITH(t.setColor(5, 1, 2, 3), Catch::Contains("setColor") && Catch::Contains("index 5"));
  CHECK_THROWS_AS(t.setNormal(3, {0, 0, 1}), std::invalid_argument);
  CHECK_THROWS_AS(t.setTexCoord(3, 0, 0), std::invalid_argument);
  CHECK_THROWS_AS(t.setW(3, -1), std::invalid_argument);
  CHECK_THROWS_AS(t.setViewPosition(-2, {0, 0, 0}), std::invalid_argument);
}

TEST_CASE("Triangle setters reject NaN and infinite values, naming them", "[triangle]") {
  Triangle t;
  CHECK_THROWS_AS(t.setVertex(0, {kNaN, 0, 0}), std::invalid_argument);
  CHECK_THROWS_WITH(t.setVertex(1, {0, kInf, 0}), Catch::Contains("vertex 1") && Catch::Contains("NaN or infinite"));
  CHECK_THROWS_WITH(t.setNormal(2, {0, 0, kNaN}), Catch::Contains("NaN"));
  CHECK_THROWS_AS(t.setTexCoord(0, kInf, 0), std::invalid_argument);
  CHECK_THROWS_AS(t.setViewPosition(0, {kNaN, kNaN, kNaN}), std::invalid_argument);
  CHECK_THROWS_AS(t.setW(0, kNaN), std::invalid_argument);
  INFO("w = 0 would divide by zero in perspective-correct interpolation");
  CHECK_THROWS_WITH(t.setW(0, 0.0f), Catch::Contains("w = 0"));
  CHECK(t.v[0] == Eigen::Vector3f::Zero());  // a rejected value is not stored
}

TEST_CASE("Triangle::setColor takes 0..255 and rejects anything else", "[triangle]") {
  Triangle t;
  CHECK_THROWS_WITH(t.setColor(0, 256, 0, 0), Catch::Contains("outside 0..255"));
  CHECK_THROWS_AS(t.setColor(0, -1, 0, 0), std::invalid_argument);
  CHECK_THROWS_AS(t.setColor(0, 0, kNaN, 0), std::invalid_argument);
  INFO("colours in 0..1 are a classic mix-up with the course's internal storage; 0..255 is the input range");
  t.setColor(0, 255, 128, 0);
  CHECK(t.color[0].isApprox(Eigen::Vector3f(1, 128 / 255.0f, 0)));
  CHECK(t.getColor().isApprox(Eigen::Vector3f(255, 128, 0)));
}

TEST_CASE("Triangle::toVector4 carries the real clip-space w, not 1", "[triangle]") {
  // The course skeleton's toVector4 sets w = 1, which makes the w_reciprocal hint a no-op.
  Triangle t;
  t.setVertex(0, {10, 20, 0.5f});
  t.setVertex(1, {30, 20, 0.6f});
  t.setVertex(2, {20, 40, 0.7f});
  t.setW(0, -2.5f);
  t.setW(1, -4.0f);
  t.setW(2, -7.0f);
  const auto v = t.toVector4();
  CHECK(v[0] == Eigen::Vector4f(10, 20, 0.5f, -2.5f));
  CHECK(v[1] == Eigen::Vector4f(30, 20, 0.6f, -4.0f));
  CHECK(v[2] == Eigen::Vector4f(20, 40, 0.7f, -7.0f));
  Triangle fresh;
  INFO("a triangle given directly in screen space has w = 1");
  CHECK(fresh.toVector4()[1].w() == 1.0f);
}
