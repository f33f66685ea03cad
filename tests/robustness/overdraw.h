#pragma once

// Test helper: how many times the exact core (framework/exact/exact_raster.h) covers each pixel, or
// each sample, of a small image; and the count as text for failure messages.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "exact_raster.h"

namespace kit_test {

struct overdraw {
  int width, height, samples;
  std::vector<int> count;  // index (y * width + x) * samples + s, +y up

  explicit overdraw(int w, int h, int samples_per_pixel = 1)
      : width(w), height(h), samples(samples_per_pixel), count(size_t(w) * h * samples_per_pixel, 0) {}

  int& at(int x, int y, int s = 0) { return count[(size_t(y) * width + x) * samples + s]; }
  int at(int x, int y, int s = 0) const { return count[(size_t(y) * width + x) * samples + s]; }

  // One sample per pixel, at its centre.
  void draw(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    rst::for_each_covered_pixel(rst::exact_triangle(a, b, c), width, height, [&](int x, int y) { ++at(x, y); });
  }
  void draw(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
            const rst::exact_samples& pattern) {
    rst::for_each_covered_sample(rst::exact_triangle(a, b, c), pattern, width, height,
                                 [&](int x, int y, int s) { ++at(x, y, s); });
  }

  // Pixels (or samples) whose count is not `expected`.
  int count_not(int expected) const {
    int n = 0;
    for (int c : count) n += c != expected;
    return n;
  }
  int total() const {
    int n = 0;
    for (int c : count) n += c;
    return n;
  }

  // Top row first; '.' for 0, the count's digit otherwise ('+' above 9). Sample 0 only.
  std::string ascii() const {
    std::string out;
    for (int y = height - 1; y >= 0; --y) {
      for (int x = 0; x < width; ++x) {
        const int c = at(x, y);
        out += c == 0 ? '.' : c > 9 ? '+' : char('0' + c);
      }
      out += '\n';
    }
    return out;
  }
};

}  // namespace kit_test
