// Image orientation and PNG round trip (framework/course/image_io.h).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>

#include "image_io.h"
#include "rasterizer.h"

namespace fs = std::filesystem;

namespace {

// A fresh folder under the system's temporary directory, removed at the end of the test.
struct temp_dir {
  fs::path path;
  temp_dir() {
    path = fs::temp_directory_path() / ("kit_image_io_" + std::to_string(::getpid()));
    fs::create_directories(path);
  }
  ~temp_dir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

constexpr int W = 9, H = 6;

}  // namespace

TEST_CASE("a pixel near the bottom-left in screen space is at the bottom-left of the PNG", "[image]") {
  // Screen space has +y up; an image file stores the top row first. A pixel set at (1, 1) must
  // appear in PNG row H - 2 (counted from the top), column 1. The classic mistake (writing the
  // buffer with y down) shows the picture upside down.
  rst::rasterizer r(W, H);
  r.set_pixel({1.5f, 1.5f, 0}, {255, 0, 0});          // red, bottom-left
  r.set_pixel({W - 1.5f, H - 1.5f, 0}, {0, 0, 255});  // blue, top-right
  temp_dir dir;
  const std::string file = (dir.path / "orientation.png").string();
  rst::write_png(file, rst::to_image(r.frame_buffer(), W, H));

  const cv::Mat png = cv::imread(file, cv::IMREAD_COLOR);  // OpenCV: row 0 is the top, BGR
  REQUIRE(png.rows == H);
  REQUIRE(png.cols == W);
  INFO("red set at screen (1, 1) must be at PNG row " << H - 2 << ", column 1");
  CHECK(png.at<cv::Vec3b>(H - 2, 1) == cv::Vec3b(0, 0, 255));
  CHECK(png.at<cv::Vec3b>(1, 1) == cv::Vec3b(0, 0, 0));
  INFO("blue set at screen (" << W - 2 << ", " << H - 2 << ") must be at PNG row 1, column " << W - 2);
  CHECK(png.at<cv::Vec3b>(1, W - 2) == cv::Vec3b(255, 0, 0));
}

TEST_CASE("write_png then read_png gives the frame buffer back", "[image]") {
  std::vector<Eigen::Vector3f> fb(W * H);
  for (int i = 0; i < W * H; ++i) fb[i] = Eigen::Vector3f(i % 256, (7 * i) % 256, 255 - i % 256);
  fb[3] = Eigen::Vector3f(12.4f, 12.6f, 300.0f);  // rounded to nearest, clamped to 255
  temp_dir dir;
  const std::string file = (dir.path / "round_trip.png").string();
  rst::write_png(file, rst::to_image(fb, W, H));
  int w = 0, h = 0;
  const auto back = rst::read_png(file, w, h);
  REQUIRE(w == W);
  REQUIRE(h == H);
  REQUIRE(back.size() == fb.size());
  CHECK(back[3] == Eigen::Vector3f(12, 13, 255));
  for (int i = 0; i < W * H; ++i) {
    if (i == 3) continue;
    INFO("pixel index " << i);
    CHECK(back[i] == fb[i]);
  }
}

TEST_CASE("image I/O errors name the file", "[image]") {
  int w = 0, h = 0;
  CHECK_THROWS_WITH(rst::read_png("/nonexistent/kit.png", w, h), Catch::Contains("/nonexistent/kit.png"));
  const cv::Mat img(2, 2, CV_8UC3, cv::Scalar(0, 0, 0));
  CHECK_THROWS_AS(rst::write_png("/nonexistent/folder/kit.png", img), std::runtime_error);
  CHECK_THROWS_AS(rst::to_image(std::vector<Eigen::Vector3f>(5), W, H), std::invalid_argument);
}
