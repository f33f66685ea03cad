#pragma once

#include <vector>

#include "image_error.h"
#include "scene.h"
#include "screen_geometry.h"

// Ground truth images (docs/students/accuracy.md), black where nothing is drawn, as the scene pipeline
// clears. Both use the exact core's snapped vertices (exact_raster.h), as the renderers measured
// against them do.
namespace kit_accuracy {

// Exact: each pixel the sum of the triangles' colours weighted by the area they cover
// (coverage_area.h). Right only where triangles do not overlap (a tessellation).
frame exact_area_image(const std::vector<flat_triangle>& triangles, int width, int height);

// Supersampled: k x k samples per pixel on a regular grid, a depth test at every sample, the
// pixel the mean of its samples. For scenes with occlusion; k = 64 for the report. Rendered in
// bands of rows so that memory stays near 64 MB whatever k.
frame supersampled_image(const std::vector<flat_triangle>& triangles, int width, int height, int k);

// For lit or textured scenes: the scene through the scene pipeline at k times its size and a box
// filter (SSAA with k x k samples per pixel; k = 8 for the report), with Phong shading (Blinn-Phong
// at every sample) when it is lit and the texture read texel by texel (nearest) when it is
// textured: many samples of the texture over each pixel's footprint.
frame pipeline_reference(const rst::scene& s, int k);

// Whether any two triangles cover a common pixel centre (then the exact area image is wrong and
// the supersampled one is the truth). Shared edges do not count: the top-left rule gives each
// centre on them to one triangle.
bool triangles_overlap(const std::vector<flat_triangle>& triangles, int width, int height);

}  // namespace kit_accuracy
