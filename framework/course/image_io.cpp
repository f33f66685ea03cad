#include "image_io.h"

#include <fmt/format.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace rst {

cv::Mat to_image(const std::vector<Eigen::Vector3f>& frame_buffer, int width, int height) {
  if (frame_buffer.size() != size_t(width) * height)
    throw std::invalid_argument(fmt::format("to_image: {} pixels for a {}x{} image", frame_buffer.size(), width, height));
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "Vector3f must be three packed floats");
  cv::Mat rgb(height, width, CV_32FC3, const_cast<Eigen::Vector3f*>(frame_buffer.data()));
  cv::Mat rgb8, bgr8;
  rgb.convertTo(rgb8, CV_8UC3);  // rounds to nearest and saturates
  cv::cvtColor(rgb8, bgr8, cv::COLOR_RGB2BGR);
  return bgr8;
}

void write_png(const std::string& path, const cv::Mat& image) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(fmt::format("cannot write {}: {}", path, e.what()));
  }
  if (!ok) throw std::runtime_error(fmt::format("cannot write {} (is the folder there and writable?)", path));
}

std::vector<Eigen::Vector3f> read_png(const std::string& path, int& width, int& height) {
  const cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) throw std::runtime_error(fmt::format("cannot read {} as an image", path));
  width = bgr.cols;
  height = bgr.rows;
  std::vector<Eigen::Vector3f> out(size_t(width) * height);
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(r, c);
      out[size_t(r) * width + c] = Eigen::Vector3f(p[2], p[1], p[0]);
    }
  return out;
}

}  // namespace rst
