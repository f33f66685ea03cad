// depth_precision: prints, as Markdown tables, the smallest distance by which two walls facing
// the camera must be apart to keep their order in the kit's float depth buffer, against the
// distance from the eye, for several zNear / zFar (the reference projection with fov 45 and
// aspect 1, the reference rasterize_triangle, an 8 x 8 image). docs/instructors/robustness.md holds its
// output.
#include <fmt/format.h>

#include <string>
#include <utility>
#include <vector>

#include "depth_precision.h"

namespace {

std::string cell(double value) { return std::isinf(value) ? "none" : fmt::format("{:.2g}", value); }

}  // namespace

int main() {
  const std::vector<std::pair<double, double>> planes{{0.1, 50},   {1e-3, 1},  {1e-3, 1e3}, {1e-3, 1e5},
                                                      {1e-2, 1e5}, {0.1, 1e5}, {1, 1e5},    {10, 1e5}};
  const std::vector<double> distances{1e-2, 1e-1, 1, 10, 100, 1e3, 1e4, 1e5};

  fmt::print("Smallest separable distance (measured; the first-order estimate in brackets) at distance d:\n\n");
  fmt::print("| zNear | zFar |");
  for (double d : distances) fmt::print(" d = {:g} |", d);
  fmt::print("\n|---|---|");
  for (size_t i = 0; i < distances.size(); ++i) fmt::print("---|");
  fmt::print("\n");
  for (const auto& [z_near, z_far] : planes) {
    const kit_robustness::camera cam{45, 1, z_near, z_far, 8, 8};
    fmt::print("| {:g} | {:g} |", z_near, z_far);
    for (double d : distances) {
      if (d < z_near || d > z_far) {
        fmt::print(" |");
        continue;
      }
      fmt::print(" {} ({}) |", cell(kit_robustness::smallest_separable_distance(cam, d)),
                 cell(kit_robustness::depth_step_estimate(z_near, z_far, d)));
    }
    fmt::print("\n");
  }

  fmt::print("\nDistance from the eye beyond which the smallest separable distance exceeds 0.1% and 1% of it:\n\n");
  fmt::print("| zNear | zFar | zFar / zNear | 0.1% | 1% |\n|---|---|---|---|---|\n");
  for (const auto& [z_near, z_far] : planes) {
    const kit_robustness::camera cam{45, 1, z_near, z_far, 8, 8};
    fmt::print("| {:g} | {:g} | {:g} | {} | {} |\n", z_near, z_far, z_far / z_near,
               cell(kit_robustness::resolution_limit(cam, 1e-3)), cell(kit_robustness::resolution_limit(cam, 1e-2)));
  }
  return 0;
}
