#pragma once

// The exactly-once rule on shared edges. A pixel whose centre lies within `ambiguous_distance` of
// an edge shared by two triangles of a mesh (same two end points, the triangles on opposite
// sides), and near no other edge and inside no other triangle, is inside the mesh: a watertight
// inside test covers it exactly once, whichever of the triangles it picks. The coverage metric
// never counts such a pixel as a single pixel (it is ambiguous); with "shared_edge_tolerance" it
// counts how many of them a submission dropped and drew twice (by how many triangles claimed each
// pixel, measured by the driver: "count_writes"; without that count, a black pixel is a dropped
// one), and charges them when either is more than that fraction of them: a few rounding slips
// pass, an inside test that is strict, or inclusive, on every edge does not.

#include <string>
#include <vector>

#include "evaluation/data/geometry.h"
#include "evaluation/metrics/metric.h"
#include "evaluation/data/outputs.h"

namespace grader {

// Per pixel (one sample at the centre, +y up, index y * width + x): 1 on a shared edge as above.
std::vector<unsigned char> shared_edge_pixels(const std::vector<screen_triangle>& triangles, int width, int height,
                                              double ambiguous_distance);

struct shared_edge_outcome {
  int pixels = 0, dropped = 0, doubled = 0;
  double errors = 0;    // charged: the dropped and the doubled pixels, each when more than the tolerance
  std::string summary;  // one line
  std::string details;  // what the mistake is, when charged
};

// Adds the charged pixels to `report` (dropped ones as missing); `tolerance` is a fraction of the
// pixels; `rest_right`: every other pixel is right, so the feedback may say what the inside test
// does; `reference_inside_test`: the test links the reference's insideTriangle, so a tie decided
// wrong is the rasterizer's own doing and the feedback says so. The details name a few of the
// charged pixels, and for each pixel drawn twice the triangles that drew it.
shared_edge_outcome check_shared_edges(const std::vector<unsigned char>& on_shared_edge, const image_data& yours,
                                       double tolerance, bool rest_right, bool reference_inside_test, pixel_report& report);

}  // namespace grader
