#pragma once

#include <cstdint>

#include "sample_pattern.h"

// How well a sample pattern estimates the coverage of a pixel by a straight edge: the sanity
// anchor of docs/students/accuracy.md, comparable with published figures for the standard patterns.
//
// An edge crosses the unit pixel at a uniformly random angle; its offset from the pixel's centre
// is uniform over the range where it crosses the pixel. The pattern's estimate is the fraction
// of its samples on the covered side; the truth is the covered area (coverage_area.h).
namespace kit_accuracy {

struct edge_sampling_error {
  double mean_abs;  // the mean of |estimate - area| over random edges
  double worst;     // the largest |estimate - area| over all edges (searched, see below)
};

// mean_abs over `random_edges` edges drawn with the seed; worst over `angles` equally spaced
// angles, at each the exact maximum over offsets: between two offsets where the edge passes
// a sample the estimate is constant and the area monotonic, so the maximum is at one of them.
edge_sampling_error measure_edge_sampling_error(const rst::sample_pattern& pattern, int random_edges, int angles,
                                                uint64_t seed);

}  // namespace kit_accuracy
