#include <algorithm>
#include <stdexcept>
#include <string>

#include "a0.h"

// A0T7 reference: mean of the clamped 3x3 neighbourhood, read from the input only.
std::vector<float> box_filter_3x3(const std::vector<float>& image, int width, int height) {
  if (width < 1 || height < 1)
    throw std::invalid_argument("box_filter_3x3: the image is " + std::to_string(width) + " x " +
                                std::to_string(height) + ", it needs at least one pixel");
  if (image.size() != size_t(width) * size_t(height))
    throw std::invalid_argument("box_filter_3x3: " + std::to_string(image.size()) + " pixels for a " +
                                std::to_string(width) + " x " + std::to_string(height) + " image");
  std::vector<float> out(image.size());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      double sum = 0.0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          sum += image[size_t(std::clamp(y + dy, 0, height - 1)) * width + std::clamp(x + dx, 0, width - 1)];
      out[size_t(y) * width + x] = float(sum / 9.0);
    }
  return out;
}
