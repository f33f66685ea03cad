#include <algorithm>
#include <stdexcept>

#include "a0.h"

// A0T7, a correct submission written differently from the reference: a separable filter, rows
// then columns, each a clamped 3-tap mean.
std::vector<float> box_filter_3x3(const std::vector<float>& image, int width, int height) {
  if (width <= 0 || height <= 0 || image.size() != size_t(width) * size_t(height))
    throw std::invalid_argument("box_filter_3x3: the image size does not match");
  std::vector<float> rows(image.size()), out(image.size());
  auto at = [&](const std::vector<float>& img, int x, int y) {
    return img[size_t(std::clamp(y, 0, height - 1)) * width + std::clamp(x, 0, width - 1)];
  };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      rows[size_t(y) * width + x] = (at(image, x - 1, y) + at(image, x, y) + at(image, x + 1, y)) / 3.0f;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      out[size_t(y) * width + x] = (at(rows, x, y - 1) + at(rows, x, y) + at(rows, x, y + 1)) / 3.0f;
  return out;
}
