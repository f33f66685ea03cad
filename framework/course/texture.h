#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

// Declared only: a task file that includes this header (through rasterizer.h or shader.h) does not
// parse OpenCV, which more than halves its compile time. Whoever makes a Texture from a cv::Mat
// includes <opencv2/core.hpp> itself.
namespace cv {
class Mat;
}

// A texture image, sampled by texture coordinates (u, v) (docs/students/conventions.md, "Texture
// coordinates"): u = 0 is the left edge of the image, u = 1 the right edge; v = 0 is the BOTTOM
// edge, v = 1 the top (the image's row 0 is its top row, as in every image file).
//
// Defined for every u, v: coordinates outside [0, 1] are clamped to the edge (clamp-to-edge), and
// a NaN coordinate reads as 0. Colours are RGB in 0..255, as in the course.
class Texture {
public:
  // Reads an image file (PNG, JPEG, ... whatever OpenCV reads); throws std::runtime_error naming
  // the file when it cannot.
  explicit Texture(const std::string& name);
  // From an 8-bit image in OpenCV's order: CV_8UC3 (BGR, as cv::imread returns) or CV_8UC1
  // (grey); row 0 is the top. Throws std::invalid_argument for any other type or an empty image.
  explicit Texture(const cv::Mat& image);

  int width = 0;
  int height = 0;

  // The nearest texel: the one whose square [i, i+1) x [j, j+1) holds (u * width, (1 - v) * height),
  // after clamping to the image. RGB 0..255.
  Eigen::Vector3f getColor(float u, float v) const;

  // Bilinear interpolation of the four texels around (u, v), with texel centres at
  // ((i + 0.5) / width, 1 - (j + 0.5) / height) and the same clamp-to-edge rule.
  // Assignment 3's bonus task: defined in the assignment's task file, not in the framework.
  Eigen::Vector3f getColorBilinear(float u, float v) const;

  // The texel in column i (0 = left) and row j (0 = top), RGB 0..255; i and j are clamped to the
  // image, so every integer is a valid argument.
  Eigen::Vector3f texel(int i, int j) const;

private:
  std::vector<Eigen::Vector3f> rgb_;  // row-major, row 0 = top
};
