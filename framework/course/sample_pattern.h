#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace rst {

// Where a pixel is sampled: offsets from the pixel's lower-left corner, in pixels, each in [0, 1]
// (pixel (x, y) covers [x, x+1) x [y, y+1); its centre is the offset (0.5, 0.5)).
struct sample_pattern {
  std::string name;
  std::vector<Eigen::Vector2f> offsets;

  int count() const { return static_cast<int>(offsets.size()); }

  // One sample at the pixel centre.
  static sample_pattern center();
  // k x k samples at the centres of a regular grid of sub-pixels (the course's 2x2 for A2T3).
  static sample_pattern grid(int k);
  // The standard multisample positions of Direct3D 11 (also Vulkan's standard sample locations)
  // for 1, 2, 4, 8 or 16 samples, mirrored vertically because this kit's y axis points up.
  static sample_pattern standard(int samples);
};

}  // namespace rst
