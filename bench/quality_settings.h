#pragma once

#include <functional>
#include <string>
#include <vector>

#include "image_error.h"
#include "scene.h"
#include "screen_geometry.h"

// The quality settings the accuracy report measures (docs/students/accuracy.md), each a way to render one
// scene. Everything a setting needs is prepared when the list is made, so that render() is the
// frame alone and can be timed.
namespace kit_accuracy {

struct quality_setting {
  std::string knob;   // the curve it belongs to, e.g. "MSAA, standard positions"
  std::string label;  // the point on it, e.g. "4"
  std::function<frame()> render;
  // Arithmetic settings: pixel centres covered twice or not at all where fixed point covers them
  // once (point_sampling.h); -1 for the others.
  std::function<long()> coverage_faults = [] { return -1L; };
};

// Anti-aliasing through the scene pipeline (effects_pipeline.h): one sample and MSAA 2 to 16 at
// the standard positions; SSAA on k x k grids (the scene at k times the size, each pixel the
// mean of its k x k block: "blur, then sample" with a box of one pixel); "sample, then blur"
// (one sample, then a 3 x 3 box blur); the edge blend filter (post_filters.h); and, for scenes
// without overlap, exact area coverage (ground_truth.h). Then, for lit scenes, the shading
// frequency at one sample (flat, Gouraud, Phong); for textured ones the texture filter at one
// sample (nearest, bilinear, trilinear with a mipmap); for the others the arithmetic of one sample per pixel
// (point_sampling.h), whose renderer draws flat colours only.
std::vector<quality_setting> quality_settings(const rst::scene& s, const std::vector<flat_triangle>& triangles,
                                              bool overlapping);

}  // namespace kit_accuracy
