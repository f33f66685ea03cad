#pragma once

// "coverage": filled triangles, pixel by pixel. The geometry (coverage_map) says which pixels are
// ambiguous: those are never counted. Every other pixel must have the expected colour (the
// reference's image) within colour_threshold per channel (default 1 of 255); a pixel left black
// where a triangle belongs is missing, one drawn where none belongs is extra, another colour (the
// wrong triangle in front, a wrong blend) is a wrong colour. With depth_tolerance, the depth
// buffer of a covered pixel must match too (one sample per pixel). Errors: all of those.
// With shared_edge_tolerance (and check_depth: the submission against the reference), the
// exactly-once rule of shared_edges.h adds its charged pixels.
// check_geometry: the expected image is the reference's; a pixel where it disagrees with the
// geometry is not counted either (and reported as a note: it would be a grader bug).

#include "evaluation/data/geometry.h"
#include "evaluation/metrics/metric.h"
#include "evaluation/data/outputs.h"

namespace grader {

metric_outcome compare_coverage(const test_spec& test, const image_data& yours, const image_data& expected,
                                const coverage_map& geometry, bool check_geometry, bool check_depth = true);

// The summary line of an image comparison.
std::string pixel_summary(const pixel_report& r, double errors, const std::string& not_counted_reason);

}  // namespace grader
