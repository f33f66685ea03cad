// Texture sampling (framework/course/texture.h): v = 0 at the bottom, clamp-to-edge, NaN, errors; and
// the procedural textures' orientation (framework/scene/procedural_texture.h).
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <opencv2/core.hpp>

#include "procedural_texture.h"
#include "texture.h"

namespace {

// A 2 x 2 BGR image: top row red, green; bottom row blue, white.
Texture two_by_two() {
  cv::Mat image(2, 2, CV_8UC3);
  image.at<cv::Vec3b>(0, 0) = {0, 0, 255};
  image.at<cv::Vec3b>(0, 1) = {0, 255, 0};
  image.at<cv::Vec3b>(1, 0) = {255, 0, 0};
  image.at<cv::Vec3b>(1, 1) = {255, 255, 255};
  return Texture(image);
}

const Eigen::Vector3f red(255, 0, 0), green(0, 255, 0), blue(0, 0, 255), white(255, 255, 255);

}  // namespace

TEST_CASE("getColor returns RGB with v = 0 at the bottom of the image") {
  const Texture t = two_by_two();
  CHECK(t.width == 2);
  CHECK(t.height == 2);
  CHECK(t.getColor(0.25f, 0.75f) == red);
  CHECK(t.getColor(0.75f, 0.75f) == green);
  CHECK(t.getColor(0.25f, 0.25f) == blue);
  CHECK(t.getColor(0.75f, 0.25f) == white);
}

TEST_CASE("getColor is defined at u, v = 0 and 1 and clamps outside [0, 1]") {
  const Texture t = two_by_two();
  CHECK(t.getColor(0, 0) == blue);
  CHECK(t.getColor(1, 1) == green);
  CHECK(t.getColor(1, 0) == white);
  CHECK(t.getColor(0, 1) == red);
  CHECK(t.getColor(-3, 7) == red);
  CHECK(t.getColor(5, -2) == white);
  const float inf = std::numeric_limits<float>::infinity();
  CHECK(t.getColor(inf, -inf) == white);
}

TEST_CASE("getColor reads a NaN coordinate as 0") {
  const Texture t = two_by_two();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  CHECK(t.getColor(nan, 0.75f) == red);
  CHECK(t.getColor(0.75f, nan) == white);
}

TEST_CASE("a grey image gives grey texels") {
  cv::Mat grey(1, 1, CV_8UC1, cv::Scalar(77));
  CHECK(Texture(grey).getColor(0.5f, 0.5f) == Eigen::Vector3f(77, 77, 77));
}

TEST_CASE("Texture names the file it cannot read and rejects other image types") {
  try {
    Texture t("/nonexistent/spot_texture.png");
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK_THAT(e.what(), Catch::Contains("/nonexistent/spot_texture.png"));
  }
  CHECK_THROWS_AS(Texture(cv::Mat()), std::invalid_argument);
  CHECK_THROWS_AS(Texture(cv::Mat(2, 2, CV_32FC3)), std::invalid_argument);
}

TEST_CASE("the orientation texture's quadrants: red bottom left, yellow top right, white bottom edge") {
  const Texture t(rst::make_orientation_texture({}));
  auto dominant = [](const Eigen::Vector3f& c) { return c / c.maxCoeff(); };
  const Eigen::Vector3f bottom_left = dominant(t.getColor(0.05f, 0.2f));
  CHECK(bottom_left.x() == 1.0f);
  CHECK(bottom_left.z() < 0.5f);
  const Eigen::Vector3f top_right = dominant(t.getColor(0.95f, 0.95f));
  CHECK(top_right.z() < 0.5f);
  CHECK(top_right.x() > 0.8f);
  CHECK(top_right.y() > 0.8f);
  CHECK(t.getColor(0.3f, 0.01f) == white);
}

TEST_CASE("the height map is high at bump centres and 0 between them") {
  rst::height_map_params p;
  p.columns = 4;
  p.rows = 2;
  const Texture t(rst::make_height_map(p));
  CHECK(t.getColor(0.125f, 0.25f).x() > 250);
  CHECK(t.getColor(0.0f, 0.0f).x() == 0);
  CHECK(t.getColor(0.25f, 0.5f).x() == 0);
}
