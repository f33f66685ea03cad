#include "texture.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

namespace {

cv::Mat read_image(const std::string& name) {
  cv::Mat image;
  try {
    image = cv::imread(name, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(fmt::format("cannot read texture {}: {}", name, e.what()));
  }
  if (image.empty())
    throw std::runtime_error(fmt::format("cannot read texture {} (missing, or not an image OpenCV reads)", name));
  return image;
}

// The texel index for a coordinate scaled to the image (0..size), clamped to 0..size-1.
int texel_index(float scaled, int size) {
  const float clamped = std::clamp(scaled, 0.0f, float(size - 1));  // also tames +-inf
  return std::min(int(std::floor(clamped)), size - 1);
}

}  // namespace

Texture::Texture(const std::string& name) : Texture(read_image(name)) {}

Texture::Texture(const cv::Mat& image) {
  if (image.empty()) throw std::invalid_argument("Texture: empty image");
  if (image.type() != CV_8UC3 && image.type() != CV_8UC1)
    throw std::invalid_argument(
        fmt::format("Texture: image type {} is neither CV_8UC3 (BGR) nor CV_8UC1 (grey)", image.type()));
  width = image.cols;
  height = image.rows;
  rgb_.resize(size_t(width) * height);
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      Eigen::Vector3f& out = rgb_[size_t(r) * width + c];
      if (image.type() == CV_8UC1) {
        out.setConstant(image.at<uchar>(r, c));
      } else {
        const cv::Vec3b p = image.at<cv::Vec3b>(r, c);
        out = Eigen::Vector3f(p[2], p[1], p[0]);
      }
    }
}

Eigen::Vector3f Texture::texel(int i, int j) const {
  i = std::clamp(i, 0, width - 1);
  j = std::clamp(j, 0, height - 1);
  return rgb_[size_t(j) * width + i];
}

Eigen::Vector3f Texture::getColor(float u, float v) const {
  if (std::isnan(u)) u = 0;
  if (std::isnan(v)) v = 0;
  return texel(texel_index(u * width, width), texel_index((1 - v) * height, height));
}
