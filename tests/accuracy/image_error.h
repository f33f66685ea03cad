#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

// Per-pixel error of an image against its ground truth (docs/students/accuracy.md). Images are frame
// buffers: RGB floats in 0..255, row 0 = the top. A pixel's error is its largest channel
// difference, as a fraction of full scale (0..1), so 1/255 is one step of an 8-bit image.
namespace kit_accuracy {

using frame = std::vector<Eigen::Vector3f>;

struct image_error {
  double mean = 0;          // mean of the pixels' errors
  double rms = 0;           // root mean square
  double max = 0;           // the largest
  double fraction_off = 0;  // the fraction of pixels off by more than 1/255
};

// Throws std::invalid_argument when the sizes differ or an image is empty.
image_error measure_error(const frame& image, const frame& truth);

// The pixels' errors as a colour image (8-bit BGR): black where exact, through the colour map's
// range up to full_scale (errors above it saturate).
cv::Mat error_heatmap(const frame& image, const frame& truth, int width, int height, double full_scale);

}  // namespace kit_accuracy
