#pragma once

#include "image_error.h"

// Image filters of the anti-aliasing settings (docs/students/accuracy.md), on frames (RGB 0..255, row 0 =
// the top). Borders repeat the edge pixels.
namespace kit_accuracy {

// A k-times larger image (width * k by height * k) to its size: each pixel the mean of its k x k
// block, a box filter of one pixel's width followed by one sample per pixel.
frame box_downsample(const frame& large, int width, int height, int k);

// A 3 x 3 box blur of an image at its own size ("sample, then blur").
frame box_blur(const frame& image, int width, int height);

// A post-process edge filter in the spirit of FXAA: where the luminance of a pixel and its four
// neighbours spans more than a threshold, the pixel is blended with the neighbour across the
// edge (the direction with the larger second difference), by how much the pixel differs from the
// mean of its neighbours. No search along the edge (FXAA's end-of-edge step).
frame edge_blend_filter(const frame& image, int width, int height);

}  // namespace kit_accuracy
