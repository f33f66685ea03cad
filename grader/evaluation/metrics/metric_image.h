#pragma once

// "image": per-pixel colour with a position-deviation allowance (as the Khronos conformance
// suite's image compare): a pixel of yours is right when some pixel of the expected image within
// position_allowance pixels (default 1, a 3 x 3 neighbourhood) has its colour within
// colour_threshold per channel (default 8 of 255), and an expected pixel is found when some pixel
// of yours within the allowance has its colour. Errors: pixels of either image without a match
// (an unmatched drawn pixel of yours is extra, an unmatched drawn expected pixel is missing).

#include "evaluation/metrics/metric.h"
#include "evaluation/data/outputs.h"

namespace grader {

metric_outcome compare_image(const test_spec& test, const image_data& yours, const image_data& expected);

}  // namespace grader
