#pragma once

#include <vector>

#include "exact_raster.h"

// Exact area coverage, the ground truth of anti-aliasing (docs/students/accuracy.md): the part of a pixel's
// square that a triangle covers. The square is clipped by the triangle's three half-planes in
// double precision (Sutherland-Hodgman) and the area of what is left is taken by the shoelace
// formula. Triangles are the exact core's snapped ones (exact_raster.h), so that the ground truth
// and the rasterizer measure the same triangle and snapping does not count as error.
namespace rst {

// The half-plane a * x + b * y + c >= 0, x and y in pixels relative to a pixel's lower-left corner.
struct half_plane {
  double a, b, c;
};

// The area of the unit square [0, 1] x [0, 1] inside all `count` half-planes, in [0, 1].
double unit_square_area_inside(const half_plane* planes, int count);

// The area of pixel (x, y)'s square [x, x + 1] x [y, y + 1] inside the triangle.
double pixel_coverage(const snapped_triangle& t, int x, int y);

// f(x, y, area) for each pixel of the image that the triangle covers a part of (area > 0). Blocks
// of pixels whose closed squares lie inside the triangle get area 1 without clipping, blocks
// outside it are skipped (the exact core's block test, exact_raster.h); the rest are clipped.
template <class Pixel>
void for_each_pixel_area(const exact_triangle& t, int width, int height, Pixel&& f) {
  constexpr int32_t lo = 0, hi = int32_t(exact::unit);  // a pixel's square, as "sample" offsets
  for (int p = 0; p < t.part_count(); ++p) {
    const snapped_triangle& s = t.part(p);
    exact_detail::for_each_block(
        s, exact_detail::pixel_box_of(s, lo, hi, lo, hi), lo, hi, lo, hi, width, height,
        [&](int x0, int x1, int y0, int y1) {
          for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) f(x, y, 1.0);
        },
        [&](int x0, int x1, int y0, int y1, const exact_detail::edge(&)[3]) {
          for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x)
              if (const double area = pixel_coverage(s, x, y); area > 0) f(x, y, area);
        });
  }
}

// The exact coverage image of triangles that do not overlap (a tessellation): the sum of the
// triangles' areas in each pixel, row y (+y up) at y * width. Where triangles overlap the sum
// exceeds what is visible; occlusion needs a supersampled reference instead (docs/students/accuracy.md).
std::vector<double> coverage_image(const std::vector<exact_triangle>& triangles, int width, int height);

}  // namespace rst
