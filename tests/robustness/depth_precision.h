#pragma once

// How finely the kit's float depth buffer separates two surfaces: walls facing the camera drawn
// through the whole pipeline with the reference A1 projection and A2 rasterize_triangle. Used by
// the robustness tests and by the depth_precision command, which prints the tables of
// docs/instructors/robustness.md.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "pipeline_scene.h"

namespace kit_robustness {

// A square facing the camera at distance d, wide enough to cover the whole image for fields of
// view up to 90 degrees and aspect ratios up to 2.
inline std::vector<Eigen::Vector3f> wall(float d) {
  return {{-2 * d, -d, -d}, {2 * d, -d, -d}, {2 * d, d, -d}, {-2 * d, d, -d}};
}

// The depth buffer after drawing wall(distance) alone, through the whole pipeline: the float
// projection matrix, clipping, the divide, the viewport's depth = (1 - z_ndc) / 2, and the
// reference rasterize_triangle's screen-space interpolation, stored as floats.
inline std::vector<float> wall_depths(const camera& cam, float distance) {
  rst::rasterizer r(cam.width, cam.height);
  const Eigen::Vector3f white(255, 255, 255);
  draw_view_space(r, cam, wall(distance), {{0, 1, 2}, {0, 2, 3}}, {white, white, white, white});
  return r.depth_buffer();
}

// Two walls keep their order under the strict less-than depth test whichever is drawn first
// exactly when the farther one's depth is strictly greater at every pixel.
inline bool strictly_behind(const std::vector<float>& nearer, const std::vector<float>& farther) {
  for (size_t i = 0; i < nearer.size(); ++i)
    if (!(nearer[i] < farther[i])) return false;
  return true;
}

// The smallest delta, on the grid distance * 2^(-k/4), from which every larger grid value up to
// delta = distance keeps the walls at `distance` and distance + delta in order; +infinity when
// even delta = distance does not. Separations are of float positions: distance + delta is
// rounded to float first.
inline double smallest_separable_at(const camera& cam, float distance) {
  const std::vector<float> nearer = wall_depths(cam, distance);
  double smallest = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= 4 * 48; ++k) {
    const float farther = float(distance + distance * std::exp2(-k / 4.0));
    if (!(farther > distance && strictly_behind(nearer, wall_depths(cam, farther)))) break;
    smallest = double(farther) - distance;
  }
  return smallest;
}

// At a single distance the answer depends on luck: a depth just below a rounding step is
// separated from anything a hair farther, and the float arithmetic of the matrix and the divide
// adds its own rounding, up to a float step of the depth. What holds for every pair of walls with
// the nearer one between `distance` and 1.09 `distance` is the largest of smallest_separable_at
// over 8 distances spread over that range.
inline double smallest_separable_distance(const camera& cam, double distance) {
  double worst = 0;
  for (int i = 0; i < 8; ++i)
    worst = std::max(worst, smallest_separable_at(cam, float(distance * std::exp2(i / 64.0))));
  return worst;
}

// First-order estimate of the same: the spacing of floats at the depth of `distance`, divided by
// the slope of depth(d) = zFar (d - zNear) / (d (zFar - zNear)), which is
// zFar zNear / ((zFar - zNear) d^2); far from the eye it grows as d^2 / zNear. Near the near
// plane (depth near 0, where floats are dense) the positions themselves are the limit: no
// separation is finer than the spacing of floats at `distance`.
inline double depth_step_estimate(double z_near, double z_far, double distance) {
  const float depth = float(z_far * (distance - z_near) / (distance * (z_far - z_near)));
  const double spacing = double(std::nextafter(depth, 2.0f)) - depth;
  const float position = float(distance);
  return std::max(spacing * (z_far - z_near) * distance * distance / (z_far * z_near),
                  double(std::nextafter(position, 2 * position)) - position);
}

// The smallest distance from the eye, on the grid zNear * 2^(k/8), k >= 1, at which the smallest
// separable distance exceeds `fraction` of the distance; +infinity if none up to zFar.
inline double resolution_limit(const camera& cam, double fraction) {
  for (int k = 1;; ++k) {  // from just beyond the near plane, where rounding may clip a wall at it
    const double d = cam.z_near * std::exp2(k / 8.0);
    if (d > cam.z_far) return std::numeric_limits<double>::infinity();
    if (smallest_separable_distance(cam, d) > fraction * d) return d;
  }
}

}  // namespace kit_robustness
