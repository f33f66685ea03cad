#include "sample_pattern.h"

#include <fmt/format.h>

#include <stdexcept>
#include <utility>

namespace rst {

sample_pattern sample_pattern::center() { return {"center", {Eigen::Vector2f(0.5f, 0.5f)}}; }

sample_pattern sample_pattern::grid(int k) {
  if (k < 1 || k > 64) throw std::invalid_argument(fmt::format("sample_pattern::grid: k = {} is not in 1..64", k));
  sample_pattern p{fmt::format("grid {}x{}", k, k), {}};
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i) p.offsets.emplace_back((i + 0.5f) / k, (j + 0.5f) / k);
  return p;
}

sample_pattern sample_pattern::standard(int samples) {
  // Offsets from the pixel centre in 1/16 pixel, Direct3D's y axis pointing down.
  using table = std::vector<std::pair<int, int>>;
  table t;
  switch (samples) {
    case 1: t = {{0, 0}}; break;
    case 2: t = {{4, 4}, {-4, -4}}; break;
    case 4: t = {{-2, -6}, {6, -2}, {-6, 2}, {2, 6}}; break;
    case 8: t = {{1, -3}, {-1, 3}, {5, 1}, {-3, -5}, {-5, 5}, {-7, -1}, {3, 7}, {7, -7}}; break;
    case 16:
      t = {{1, 1},  {-1, -3}, {-3, 2}, {4, -1},  {-5, -2}, {2, 5},  {5, 3},  {3, -5},
           {-2, 6}, {0, -7},  {-4, -6}, {-6, 4}, {-8, 0},  {7, -4}, {6, 7},  {-7, -8}};
      break;
    default:
      throw std::invalid_argument(
          fmt::format("sample_pattern::standard: {} samples; the standard patterns have 1, 2, 4, 8 or 16", samples));
  }
  sample_pattern p{fmt::format("standard {}", samples), {}};
  for (auto [dx, dy] : t) p.offsets.emplace_back(0.5f + dx / 16.0f, 0.5f - dy / 16.0f);
  return p;
}

}  // namespace rst
