#include <algorithm>
#include <cmath>

#include "a2.h"
#include "barycentric.h"
#include "rasterizer.h"

// A2T3 (bonus): rst::rasterizer::rasterize_triangle_msaa
//
// Anti-aliasing by taking several samples per pixel (`a2 --msaa` uses the 2 x 2 grid). The same
// as A2T2, but for every sample s of pattern() instead of the pixel centre alone:
//   - the sample sits at (x + pattern().offsets[s].x(), y + pattern().offsets[s].y());
//   - each sample has its own depth, sample_depth(x, y, s) (cleared to +inf), and its own colour,
//     set_sample(x, y, s, colour);
//   - a covered sample whose depth is less than sample_depth(x, y, s) takes the triangle's depth
//     and colour (t.getColor()).
// After draw() the framework resolves the samples: each pixel becomes the average of its
// samples' colours. Do not write frame_buf here.
//
// Pitfall: keeping one depth and one colour per pixel and scaling the colour by the covered
// fraction darkens every edge, also the edge the two triangles share ("black edges"): the
// samples that the nearer triangle does not cover must keep the colour behind them.
void rst::rasterizer::rasterize_triangle_msaa(const Triangle& t) {
  // TODO A2T3: the per-sample version of rasterize_triangle.
}
