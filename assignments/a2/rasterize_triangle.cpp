#include <algorithm>
#include <cmath>

#include "a2.h"
#include "barycentric.h"
#include "rasterizer.h"

// A2T2: rst::rasterizer::rasterize_triangle
//
// Fills one triangle t, already in screen space (t.v[i] = (x, y, depth), see
// docs/students/conventions.md), into the frame buffer with the depth test:
//   1. find the triangle's bounding box and clamp it to the image, [0, width) x [0, height);
//   2. for every pixel (x, y) in it, test the pixel centre: insideTriangle(x + 0.5, y + 0.5, t.v);
//   3. for a covered pixel, interpolate the depth at the centre from the vertices' depths with
//      the barycentric coordinates: auto [alpha, beta, gamma] = computeBarycentric2D(px, py, t.v);
//      depth after the perspective divide is affine in screen space, so the plain weighted sum
//      alpha * z0 + beta * z1 + gamma * z2 is exact (no w correction is needed for depth);
//   4. z-buffer: smaller depth is closer. If the depth is less than depth_buf[get_index(x, y)],
//      store it there and write the colour with set_pixel({x, y, depth}, t.getColor()).
//
// Members you can use: width, height, depth_buf, get_index(x, y), set_pixel(point, colour).
// get_index throws for pixels outside the image: clamp the box, do not index past it.
void rst::rasterizer::rasterize_triangle(const Triangle& t) {
  // TODO A2T2: bounding box, inside test, depth interpolation, z-buffer.
}
