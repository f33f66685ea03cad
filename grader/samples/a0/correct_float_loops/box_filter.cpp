#include <algorithm>
#include <stdexcept>

#include "a0.h"

// A0T7: a lambda that reads a clamped pixel, nine reads per output pixel, in float.
std::vector<float> box_filter_3x3(const std::vector<float>& image, int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("box_filter_3x3: the image has no pixels");
  if (int(image.size()) != width * height) throw std::invalid_argument("box_filter_3x3: size is not width * height");
  auto at = [&](int x, int y) {
    x = std::clamp(x, 0, width - 1);
    y = std::clamp(y, 0, height - 1);
    return image[y * width + x];
  };
  std::vector<float> out(image.size());
  for (int y = 0; y < height; y++)
    for (int x = 0; x < width; x++) {
      float sum = 0;
      for (int dy = -1; dy <= 1; dy++)
        for (int dx = -1; dx <= 1; dx++) sum += at(x + dx, y + dy);
      out[y * width + x] = sum / 9.0f;
    }
  return out;
}
