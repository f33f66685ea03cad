#pragma once

// Screen-space triangles and what they cover, computed from the geometry alone (as the Khronos
// conformance suite's rasterization verifier does): a sample is covered, not covered, or
// ambiguous when it lies within a stated distance of an edge (or where two triangles' depths tie),
// so that no rounding, fill-rule or vertex-snapping difference can cost points.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace grader {

struct screen_triangle {
  Eigen::Vector3d v[3];   // (x, y, depth) in pixels, +y up
  Eigen::Vector3d color;  // RGB 0..255
  Eigen::Vector3d w{1, 1, 1};  // the vertices' clip-space w (1 for a test's screen triangles)

  double signed_area() const;  // twice the area; > 0 counter-clockwise
  bool clockwise() const { return signed_area() < 0; }
  // Depth at (x, y) on the triangle's plane (NaN for a degenerate triangle).
  double depth_at(double x, double y) const;
  // Depth at (x, y) by the course skeleton's w_reciprocal hint applied to the real w: the
  // barycentric weights divided by w, z_interpolated = sum(alpha_i z_i / w_i) / sum(alpha_i / w_i),
  // which is perspective-correct interpolation of a value that is already affine on screen.
  double depth_w_reciprocal(double x, double y) const;
  // Distance from (x, y) to the nearest of the three edges (segments).
  double edge_distance(double x, double y) const;
  // Strictly inside (all three edge functions of one sign, none zero).
  bool inside(double x, double y) const;
  // Inside by the top-left rule, as the reference's insideTriangle decides (docs/students/conventions.md):
  // a point on an edge is inside when the edge is a top or a left one.
  bool inside_top_left(double x, double y) const;
};

// Distance from (x, y) to the segment a -> b (x and y of a and b).
double segment_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double x, double y);

// [{"v": [[x, y, z] x 3], "color": [r, g, b], "w": [w0, w1, w2] (optional)}, ...]; false with a
// message when malformed.
bool parse_triangles(const nlohmann::json& j, std::vector<screen_triangle>& out, std::string& error);
// [[x, y, z] x 3] (for call arguments), colour black.
screen_triangle triangle_from_vertices(const nlohmann::json& v);

// Sample offsets from a pixel's lower-left corner: 1 = the centre, 4 = the 2 x 2 grid.
std::vector<Eigen::Vector2d> sample_offsets(int samples);

struct coverage_map {
  int width = 0, height = 0, samples = 1;
  // Per pixel, +y up, index y * width + x.
  std::vector<unsigned char> ambiguous;  // some sample is within the distance of an edge, or a depth tie
  std::vector<unsigned char> covered;    // number of samples covered by some triangle
  std::vector<int> winner;               // single sample: the nearest covering triangle, or -1
  std::vector<Eigen::Vector3f> color;    // what the pixel should be: the mean of its samples' colours
  std::vector<float> depth;              // single sample: the winner's depth (+inf when none)
  // One sample: the pixels on shared edges (shared_edges.h); empty unless the test checks them.
  std::vector<unsigned char> on_shared_edge;

  size_t at(int x, int y) const { return size_t(y) * width + x; }
};

// The z-buffer's result, sample by sample: the nearest covering triangle wins (smaller depth is
// closer); a sample within `ambiguous_distance` of any edge, or covered by two triangles whose
// depths differ by at most `depth_tie`, is ambiguous.
coverage_map classify(const std::vector<screen_triangle>& triangles, int width, int height, int samples,
                      double ambiguous_distance, double depth_tie);

}  // namespace grader
