#include "evaluation/metrics/metric_image.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "evaluation/metrics/metric_coverage.h"

namespace grader {

namespace {

bool close(const float* a, const float* b, float threshold) {
  return std::abs(a[0] - b[0]) <= threshold && std::abs(a[1] - b[1]) <= threshold && std::abs(a[2] - b[2]) <= threshold;
}
bool black(const float* c) { return std::max({c[0], c[1], c[2]}) <= 0.5f; }

// Whether image `a` at (x, y) has a counterpart in `b` within the allowance.
bool matched(const image_data& a, const image_data& b, int x, int y, int allowance, float threshold) {
  const float* c = a.rgb(x, y);
  for (int dy = -allowance; dy <= allowance; ++dy)
    for (int dx = -allowance; dx <= allowance; ++dx) {
      const int qx = x + dx, qy = y + dy;
      if (qx < 0 || qy < 0 || qx >= b.width || qy >= b.height) continue;
      if (close(c, b.rgb(qx, qy), threshold)) return true;
    }
  return false;
}

}  // namespace

metric_outcome compare_image(const test_spec& test, const image_data& yours, const image_data& expected) {
  const float threshold = float(param(test.metric, "colour_threshold", 8));
  const int allowance = int(param(test.metric, "position_allowance", 1));
  pixel_report r;
  r.width = expected.width;
  r.height = expected.height;
  r.status.assign(size_t(r.width) * r.height, pixel_status::agree);
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      pixel_status& s = r.status[size_t(y) * r.width + x];
      const bool yours_ok = matched(yours, expected, x, y, allowance, threshold);
      const bool expected_ok = matched(expected, yours, x, y, allowance, threshold);
      if (yours_ok && expected_ok) continue;
      const bool yours_black = black(yours.rgb(x, y)), expected_black = black(expected.rgb(x, y));
      if (!yours_ok && !yours_black && (expected_ok || expected_black)) {
        s = pixel_status::extra;
        ++r.extra;
      } else if (!expected_ok && !expected_black && (yours_ok || yours_black)) {
        s = pixel_status::missing;
        ++r.missing;
      } else if (!yours_ok && yours_black) {
        s = pixel_status::missing;
        ++r.missing;
      } else {
        s = pixel_status::wrong_colour;
        ++r.wrong_colour;
      }
    }
  metric_outcome out;
  out.errors = r.missing + r.extra + r.wrong_colour;
  out.summary = pixel_summary(r, out.errors, "") +
                fmt::format(" (each pixel may match within {} pixel{}; colour tolerance {} of 255 per channel)",
                            allowance, allowance == 1 ? "" : "s", threshold);
  out.pixels = std::move(r);
  return out;
}

}  // namespace grader
