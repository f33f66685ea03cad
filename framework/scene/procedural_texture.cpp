#include "procedural_texture.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace rst {

namespace {

void check_size(const char* what, int width, int height) {
  if (width < 2 || height < 2)
    throw std::invalid_argument(fmt::format("{}: size {}x{} is too small (at least 2x2)", what, width, height));
}

// The letter F, upright, with its box's lower-left corner at (x, y) (image pixels, y down) and
// size w x h.
void draw_f(cv::Mat& image, int x, int y, int w, int h, const cv::Scalar& colour) {
  const int stroke = std::max(1, w / 4);
  cv::rectangle(image, cv::Rect(x, y - h, stroke, h), colour, cv::FILLED);                    // stem
  cv::rectangle(image, cv::Rect(x, y - h, w, stroke), colour, cv::FILLED);                    // top bar
  cv::rectangle(image, cv::Rect(x, y - h / 2 - stroke / 2, w * 3 / 4, stroke), colour, cv::FILLED);  // middle bar
}

}  // namespace

cv::Mat make_orientation_texture(const orientation_texture_params& p) {
  check_size("make_orientation_texture", p.width, p.height);
  if (p.cells < 2 || p.cells % 2 != 0)
    throw std::invalid_argument(fmt::format("make_orientation_texture: cells = {} must be even and >= 2", p.cells));
  // BGR colours of the quadrants, light and dark checker shades.
  const cv::Vec3b light[2][2] = {{{90, 90, 240}, {90, 220, 90}},     // bottom: red, green
                                 {{240, 120, 70}, {70, 230, 240}}};  // top: blue, yellow
  cv::Mat image(p.height, p.width, CV_8UC3);
  for (int r = 0; r < p.height; ++r)
    for (int c = 0; c < p.width; ++c) {
      const int top = r < p.height / 2 ? 1 : 0;  // row 0 is the top of the image: v = 1
      const int right = c >= p.width / 2 ? 1 : 0;
      const int cell_u = c * p.cells / p.width, cell_v = r * p.cells / p.height;
      cv::Vec3b colour = light[top][right];
      if ((cell_u + cell_v) % 2 == 1) colour = colour * 0.7;
      if (cell_v == p.cells - 1) colour = cv::Vec3b(255, 255, 255);  // the bottom border, v near 0
      image.at<cv::Vec3b>(r, c) = colour;
    }
  const int qw = p.width / 2, qh = p.height / 2;
  for (int top = 0; top < 2; ++top)
    for (int right = 0; right < 2; ++right) {
      const int w = qw * 2 / 5, h = qh / 2;
      const int x = right * qw + (qw - w) / 2, y = (1 - top) * qh + (qh + h) / 2;
      draw_f(image, x, y, w, h, cv::Scalar(30, 30, 30));
    }
  return image;
}

cv::Mat make_height_map(const height_map_params& p) {
  check_size("make_height_map", p.width, p.height);
  if (p.columns < 1 || p.rows < 1 || !(p.radius > 0 && p.radius <= 0.5f))
    throw std::invalid_argument(fmt::format("make_height_map: {} x {} bumps of radius {} (need >= 1 x 1, 0 < radius <= 0.5)",
                                            p.columns, p.rows, p.radius));
  const float pi = 3.14159265358979f;
  cv::Mat image(p.height, p.width, CV_8UC1);
  for (int r = 0; r < p.height; ++r)
    for (int c = 0; c < p.width; ++c) {
      // Position in cells, and its offset from the centre of its cell.
      const float x = (c + 0.5f) * p.columns / p.width, y = (r + 0.5f) * p.rows / p.height;
      const float dx = x - std::floor(x) - 0.5f, dy = y - std::floor(y) - 0.5f;
      const float d = std::sqrt(dx * dx + dy * dy) / p.radius;
      const float c2 = d < 1 ? std::cos(d * pi / 2) : 0.0f;
      image.at<uchar>(r, c) = cv::saturate_cast<uchar>(255 * c2 * c2);
    }
  return image;
}

}  // namespace rst
