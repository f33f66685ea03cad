#pragma once

// The classic mistakes (docs/instructors/grader.md) that are a transformation of the reference's OUTPUT,
// computed here; the others are a transformation of the INPUT, run by the reference driver
// (mistakes_for in evaluation.h gives both).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "evaluation/evaluation.h"
#include "evaluation/data/outputs.h"

namespace grader {

// The mistake models that are the course skeleton's conventions (A3: the ambient term per light,
// the eye at (0, 0, 10), the course's tangent, displacement without / 255): the ids a rubric file's
// conventions recognised by a model may name (rubric_file.h).
const std::vector<std::string>& convention_models();

// The output of an output-only model (input null) for this test, from the reference's output;
// empty when the model does not apply.
std::optional<driver_output> output_model(const mistake_model& model, const test_spec& test,
                                          const driver_output& expected);

// The mistake named when a test that draws with the depth test (A2T2, A2T3) gets an all-black
// image: "depth_never_passes" (a comparison that is never true against the +inf the depth
// buffer starts at), or the stub; empty for other tests.
std::optional<mistake_model> nothing_drawn_mistake(const test_spec& t);

// The lecture's M_ortho * M_persp->ortho with the given n and f (the reference has n = -zNear,
// f = -zFar), t = tan(fov / 2) * |n| with the fov in degrees, or taken as radians.
Eigen::Matrix4d lecture_projection(double fov, double aspect, double n, double f, bool fov_as_radians);

// How a model's rasterizer takes a pixel's depth: on the triangle's plane at the pixel centre,
// or by the course skeleton's w_reciprocal hint (screen_triangle::depth_w_reciprocal).
enum class model_depth { plane, w_reciprocal };

// A rasterizer with one depth and one colour per pixel: each triangle in drawing order, each pixel
// it touches, its depth at the pixel centre against the pixel's, and its colour scaled by its
// covered fraction of the samples. With several samples this is per-triangle blending ("black
// edges"); with one, a plain z-buffer.
image_data one_depth_per_pixel_image(const std::vector<screen_triangle>& triangles, int width, int height, int samples,
                                     model_depth depth = model_depth::plane);

// MSAA with a depth and a colour per sample, each covered sample's colour scaled by the triangle's
// covered fraction of the pixel (coverage counted twice: the resolve averages the samples); the
// samples' colours averaged per pixel, as the framework resolves them.
image_data colour_times_coverage_image(const std::vector<screen_triangle>& triangles, int width, int height,
                                      int samples);

// MSAA with each sample stored at get_index(x, y) + s instead of get_sample_index(x, y, s) =
// get_index(x, y) * n + s (get_index(x, y) = (height - 1 - y) * width + x): neighbouring pixels'
// samples share cells, and the framework's resolve averages the cells p * n .. p * n + n - 1 of
// pixel p, which hold other pixels' samples.
image_data sample_index_overlap_image(const std::vector<screen_triangle>& triangles, int width, int height,
                                      int samples);

}  // namespace grader
