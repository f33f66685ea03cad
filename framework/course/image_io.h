#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace rst {

// The frame buffer (RGB floats in 0..255, row 0 = top of the image, see rasterizer.h) as an 8-bit
// BGR image for OpenCV: each channel rounded to the nearest integer and clamped to 0..255.
cv::Mat to_image(const std::vector<Eigen::Vector3f>& frame_buffer, int width, int height);

// Writes an image as PNG; throws std::runtime_error naming the path when it cannot.
void write_png(const std::string& path, const cv::Mat& image);

// Reads a PNG written by write_png back into a frame buffer (RGB 0..255, row 0 = top).
std::vector<Eigen::Vector3f> read_png(const std::string& path, int& width, int& height);

}  // namespace rst
