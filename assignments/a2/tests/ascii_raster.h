#pragma once

// Small images as text, for the A2 public tests: what your rasterizer drew next to what was
// expected, one character per pixel, the top row (y = height - 1) first, as in the image.

#include <Eigen/Core>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "rasterizer.h"

namespace a2_test {

// rows[0] is the top row of the image (y = height - 1), rows.back() the bottom row (y = 0).
using raster = std::vector<std::string>;

inline char& at(raster& r, int x, int y) { return r[r.size() - 1 - y][x]; }
inline char at(const raster& r, int x, int y) { return r[r.size() - 1 - y][x]; }

// One character per pixel of the frame buffer, from classify(colour of pixel (x, y)).
inline raster picture(const rst::rasterizer& r, const std::function<char(const Eigen::Vector3f&)>& classify) {
  raster out(r.buffer_height(), std::string(r.buffer_width(), '.'));
  for (int y = 0; y < r.buffer_height(); ++y)
    for (int x = 0; x < r.buffer_width(); ++x) at(out, x, y) = classify(r.frame_buffer()[r.get_index(x, y)]);
  return out;
}

// '#' for a pixel that was drawn (not black), '.' for one left black.
inline raster coverage(const rst::rasterizer& r) {
  return picture(r, [](const Eigen::Vector3f& c) { return c.sum() > 0 ? '#' : '.'; });
}

// Pixels where the two disagree; '?' in `expected` is a pixel that is not checked.
inline int mismatches(const raster& yours, const raster& expected) {
  int n = 0;
  for (size_t i = 0; i < expected.size(); ++i)
    for (size_t j = 0; j < expected[i].size(); ++j)
      if (expected[i][j] != '?' && yours[i][j] != expected[i][j]) ++n;
  return n;
}

// The picture moved down by one row (pixel (x, y) shown at (x, y - 1)), as the (height - y) * width + x
// indexing bug draws it.
inline raster shifted_down(const raster& r) {
  raster out(r.size(), std::string(r[0].size(), '.'));
  for (size_t i = 0; i + 1 < r.size(); ++i) out[i + 1] = r[i];
  return out;
}

inline raster upside_down(const raster& r) { return raster(r.rbegin(), r.rend()); }

// yours | expected | difference, with y labels on the left and x digits below. In the difference,
// for a coverage raster ('#' / '.'): 'x' = expected but missing, '+' = drawn but not expected;
// for other rasters: '!' = differs; '.' = agrees; '?' = not checked.
inline std::string side_by_side(const raster& yours, const raster& expected) {
  std::ostringstream out;
  const size_t w = expected[0].size();
  auto pad = [&](const std::string& s) { return s + std::string(w + 3 > s.size() ? w + 3 - s.size() : 1, ' '); };
  out << "      " << pad("yours") << pad("expected") << "difference\n";
  for (size_t i = 0; i < expected.size(); ++i) {
    std::string diff(w, '.');
    for (size_t j = 0; j < w; ++j) {
      const char e = expected[i][j], y = yours[i][j];
      if (e == '?')
        diff[j] = '?';
      else if (e != y)
        diff[j] = e == '#' && y == '.' ? 'x' : e == '.' && y == '#' ? '+' : '!';
    }
    const int row_y = int(expected.size() - 1 - i);
    out << "  y=" << row_y << (row_y < 10 ? " " : "") << pad(yours[i]) << pad(expected[i]) << diff << "\n";
  }
  std::string digits;
  for (size_t j = 0; j < w; ++j) digits += char('0' + j % 10);
  out << "  x = " << pad(digits) << pad(digits) << digits << "\n";
  return out.str();
}

inline raster rows(std::initializer_list<const char*> lines) { return raster(lines.begin(), lines.end()); }

}  // namespace a2_test
