#pragma once

#include <vector>

#include "image_error.h"
#include "screen_geometry.h"

// One sample per pixel, at its centre, with the depth test, in three arithmetics (the
// "arithmetic" knob of docs/students/accuracy.md):
//   fixed point  the exact core (exact_raster.h): vertices snapped to 1/256 pixel, integer edge
//                functions, the top-left rule; watertight by construction;
//   double, float  edge functions of the unsnapped vertices in that type, the top-left rule by
//                the sign of each edge's direction, as a straightforward float rasterizer does.
namespace kit_accuracy {

enum class arithmetic { fixed_point, double_precision, single_precision };

const char* arithmetic_name(arithmetic a);

struct point_sampled {
  frame image;
  // Pixel centres covered by more than one triangle plus centres inside the union of a
  // tessellation that no triangle covered, counted against the fixed-point coverage: 0 for a
  // watertight rasterizer.
  size_t coverage_faults = 0;
};

// fixed_coverage: how many triangles cover each centre in fixed point (row y at y * width), or
// empty to skip counting faults.
point_sampled render_point_sampled(const std::vector<flat_triangle>& triangles, int width, int height, arithmetic a,
                                   const std::vector<int>& fixed_coverage = {});

// How many triangles cover each pixel centre, in fixed point (row y, +y up, at y * width).
std::vector<int> fixed_point_coverage_counts(const std::vector<flat_triangle>& triangles, int width, int height);

}  // namespace kit_accuracy
