#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "sample_pattern.h"

// Exact triangle coverage (docs/instructors/robustness.md): screen coordinates are snapped to a grid of
// 1/256 pixel (8 sub-pixel bits, round to nearest, as Direct3D 11 specifies), edge functions are
// evaluated in 64-bit integers, and a sample exactly on an edge belongs to the triangle when the
// edge is a top or left edge (docs/students/conventions.md, +y up). Triangles that share an edge therefore
// cover each sample exactly once; the winding does not change coverage; a triangle whose snapped
// area is zero covers nothing.
//
// Traversal visits the triangle's bounding box, clamped to the image, in 8 x 8 blocks: a block
// that no sample of which can be inside is skipped, a block entirely inside is visited without
// per-sample tests, the others are tested with incremental edge functions. Visitors are template
// callbacks; nothing is allocated per pixel.
namespace rst {

namespace exact {
inline constexpr int subpixel_bits = 8;
inline constexpr int64_t unit = int64_t(1) << subpixel_bits;  // one pixel in grid units
// Vertices with |x|, |y| <= guard_band pixels are snapped as they are. Bounds that follow (all in
// grid units, 2^29 = guard_band * unit): coordinates <= 2^29, edge vectors <= 2^30, a sample in
// the image minus a vertex < 2^30 (images are at most 2^14 pixels), so an edge function
// dx * (Y - y0) - dy * (X - x0) is below 2^61 and never overflows 64 bits. A triangle with a vertex
// beyond the guard band is first clipped to the square [-guard_band, guard_band]^2 in double
// precision (docs/instructors/robustness.md).
inline constexpr double guard_band = 2097152.0;  // 2^21 pixels
inline constexpr int max_image_size = 16384;     // = 2^14, rst::rasterizer's limit too

// A coordinate in pixels to grid units: round to nearest (ties to even, the default rounding
// mode). Adding and subtracting 1.5 * 2^52 rounds a double below 2^51 in magnitude to an integer
// in the current rounding mode, without a call into libm.
inline constexpr double round_constant = 6755399441055744.0;
inline int64_t snap(double pixels) { return int64_t((pixels * double(unit) + round_constant) - round_constant); }
}  // namespace exact

// A counter-clockwise triangle with non-zero area, vertices in grid units.
struct snapped_triangle {
  int64_t x[3], y[3];
};

// One screen-space triangle, validated and snapped. Usually one snapped triangle; a triangle
// reaching beyond the guard band becomes the fan of its clipped polygon (up to five).
class exact_triangle {
 public:
  // The x and y of v[0], v[1], v[2] (a Triangle's v). Throws std::invalid_argument naming the
  // vertex when a coordinate is NaN or infinite.
  explicit exact_triangle(const Eigen::Vector3f* v);
  exact_triangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

  int part_count() const { return parts; }
  const snapped_triangle& part(int i) const { return part_[i]; }
  bool empty() const { return parts == 0; }

 private:
  // Vertices beyond the guard band, NaN or infinite (exact_raster.cpp).
  void clip_or_reject(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);
  void add_part(const int64_t (&x)[3], const int64_t (&y)[3], int64_t polygon_orientation);

  snapped_triangle part_[5];
  int parts = 0;
};

// Inline: for small triangles this is a good part of the work.
inline exact_triangle::exact_triangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  // |x| <= guard_band is false for NaN and infinities too: one test for all three cases.
  auto in_band = [](const Eigen::Vector2d& p) {
    return (std::abs(p.x()) <= exact::guard_band) & (std::abs(p.y()) <= exact::guard_band);
  };
  if (!(in_band(a) & in_band(b) & in_band(c))) {
    clip_or_reject(a, b, c);
    return;
  }
  const int64_t x[3] = {exact::snap(a.x()), exact::snap(b.x()), exact::snap(c.x())};
  const int64_t y[3] = {exact::snap(a.y()), exact::snap(b.y()), exact::snap(c.y())};
  add_part(x, y, 0);
}

inline exact_triangle::exact_triangle(const Eigen::Vector3f* v)
    : exact_triangle(v[0].head<2>().cast<double>(), v[1].head<2>().cast<double>(), v[2].head<2>().cast<double>()) {}

// Keeps the triangle when its snapped area is non-zero and, for a part of a clipped polygon
// (polygon_orientation != 0), of the polygon's orientation.
inline void exact_triangle::add_part(const int64_t (&x)[3], const int64_t (&y)[3], int64_t polygon_orientation) {
  const int64_t area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
  if (area == 0 || (polygon_orientation != 0 && (area > 0) != (polygon_orientation > 0))) return;
  snapped_triangle& t = part_[parts++];
  // Clockwise triangles are traversed as their counter-clockwise reordering.
  const int i1 = area > 0 ? 1 : 2, i2 = area > 0 ? 2 : 1;
  t.x[0] = x[0], t.y[0] = y[0];
  t.x[1] = x[i1], t.y[1] = y[i1];
  t.x[2] = x[i2], t.y[2] = y[i2];
}

// Sample positions as offsets from a pixel's lower-left corner, in grid units (a pattern's
// offsets snapped like vertices; the course's 2x2 grid and the Direct3D patterns lie on the grid).
class exact_samples {
 public:
  explicit exact_samples(const sample_pattern& pattern);
  int count() const { return int(x.size()); }

  std::vector<int32_t> x, y;
  int32_t min_x = 0, max_x = 0, min_y = 0, max_y = 0;
};

namespace exact_detail {

// Edge function E(X, Y) = a * (X - x0) + b * (Y - y0) + bias, >= 0 where a sample is covered:
// a = -dy, b = dx for the counter-clockwise edge (dx, dy) from (x0, y0); bias = -1 unless the edge
// is a top or left edge, so that E = 0 counts only there.
struct edge {
  int64_t a, b, x0, y0, bias;
  int64_t at(int64_t X, int64_t Y) const { return a * (X - x0) + b * (Y - y0) + bias; }
};

inline void make_edges(const snapped_triangle& t, edge (&e)[3]) {
  for (int k = 0; k < 3; ++k) {
    const int j = (k + 1) % 3;
    const int64_t dx = t.x[j] - t.x[k], dy = t.y[j] - t.y[k];
    // +y up, counter-clockwise: a left edge runs downwards, a top edge is horizontal and runs leftwards.
    const bool top_left = dy < 0 || (dy == 0 && dx < 0);
    e[k] = {-dy, dx, t.x[k], t.y[k], top_left ? 0 : -1};
  }
}

// floor(a / unit): an arithmetic shift (C++20 defines it; GCC and Clang always did), no division.
inline int64_t floor_units(int64_t a) { return a >> exact::subpixel_bits; }

inline int clamp_to_int(int64_t v, int lo, int hi) { return int(std::clamp<int64_t>(v, lo, hi)); }

inline constexpr int block = 8;

// The pixels that can hold a covered sample, [x0, x1) x [y0, y1), not clamped to the image: pixel
// p can when p * unit + [min, max] meets the triangle's [lo, hi]. Sample offsets lie in
// [min_x, max_x] x [min_y, max_y].
struct pixel_box {
  int64_t x0, x1, y0, y1;
};

inline pixel_box pixel_box_of(const snapped_triangle& t, int32_t min_x, int32_t max_x, int32_t min_y, int32_t max_y) {
  const int64_t lo_x = std::min({t.x[0], t.x[1], t.x[2]}), hi_x = std::max({t.x[0], t.x[1], t.x[2]});
  const int64_t lo_y = std::min({t.y[0], t.y[1], t.y[2]}), hi_y = std::max({t.y[0], t.y[1], t.y[2]});
  return {-floor_units(max_x - lo_x), floor_units(hi_x - min_x) + 1, -floor_units(max_y - lo_y),
          floor_units(hi_y - min_y) + 1};
}

// Visits the blocks of the pixel box b, clamped to the image, that hold a covered sample:
// full(x0, x1, y0, y1) when every sample of pixels [x0, x1) x [y0, y1) is covered,
// partial(x0, x1, y0, y1, edges) otherwise.
template <class Full, class Partial>
void for_each_block(const snapped_triangle& t, const pixel_box& b, int32_t min_x, int32_t max_x, int32_t min_y,
                    int32_t max_y, int width, int height, Full&& full, Partial&& partial) {
  edge e[3];
  make_edges(t, e);
  const int x0 = clamp_to_int(b.x0, 0, width), x1 = clamp_to_int(b.x1, 0, width);
  const int y0 = clamp_to_int(b.y0, 0, height), y1 = clamp_to_int(b.y1, 0, height);
  for (int by = y0; by < y1; by += block) {
    const int by1 = std::min(by + block, y1);
    const int64_t Y = by * exact::unit + min_y, h = (by1 - 1 - by) * exact::unit + max_y - min_y;
    for (int bx = x0; bx < x1; bx += block) {
      const int bx1 = std::min(bx + block, x1);
      const int64_t X = bx * exact::unit + min_x, w = (bx1 - 1 - bx) * exact::unit + max_x - min_x;
      bool inside = true, outside = false;
      for (const edge& k : e) {
        // E is affine: its extremes over the block's sample rectangle are at corners.
        const int64_t c = k.at(X, Y), ex = k.a * w, ey = k.b * h;
        const int64_t hi = c + std::max<int64_t>(ex, 0) + std::max<int64_t>(ey, 0);
        const int64_t lo = c + std::min<int64_t>(ex, 0) + std::min<int64_t>(ey, 0);
        outside |= hi < 0;
        inside &= lo >= 0;
      }
      if (outside) continue;
      if (inside)
        full(bx, bx1, by, by1);
      else
        partial(bx, bx1, by, by1, e);
    }
  }
}

// Narrow triangles: a pixel box at most narrow_width pixels wide and narrow_height high is visited
// row by row without blocks, its edge functions in 32 bits. Bound: such a box's triangle spans
// less than 9 * 256 grid units in x and 257 * 256 in y (so do its edge vectors), the 8 lanes of a
// row lie within 17 * 256 of each vertex in x, the rows and the one after them within 258 * 256 in
// y, so |E| < 65792 * 4352 + 2304 * 66048 + 1 < 2^29.
inline constexpr int narrow_width = 8, narrow_height = 256;

inline bool is_narrow(const pixel_box& b) { return b.x1 - b.x0 <= narrow_width && b.y1 - b.y0 <= narrow_height; }

// The bits i < 32 of a non-zero mask that are set form one run [first, last].
inline int lowest_bit(uint32_t m) {
#if defined(__GNUC__)
  return __builtin_ctz(m);
#else
  int i = 0;
  while (!(m >> i & 1u)) ++i;
  return i;
#endif
}
inline int highest_bit(uint32_t m) {
#if defined(__GNUC__)
  return 31 - __builtin_clz(m);
#else
  int i = 31;
  while (!(m >> i & 1u)) --i;
  return i;
#endif
}

// The three edge functions at the centres of pixels x0 .. x0 + 7 of one row, in 32 bits; one
// addition per edge and lane moves them a row up. covered() has bit i set when centre i is inside
// all three edges.
#if defined(__SSE2__)
class narrow_row {
 public:
  // Edge k is c[k] at the first centre, steps by s[k] a column right and by up[k] a row up.
  narrow_row(const int32_t (&c)[3], const int32_t (&s)[3], const int32_t (&step_up)[3]) {
    for (int k = 0; k < 3; ++k) {
      // (0, s, 2s, 3s) from one broadcast, by shifting whole lanes: no scalar inserts.
      const __m128i step = _mm_set1_epi32(s[k]);
      const __m128i ramp = _mm_add_epi32(_mm_add_epi32(_mm_slli_si128(step, 4), _mm_slli_si128(step, 8)),
                                         _mm_slli_si128(step, 12));
      lo[k] = _mm_add_epi32(_mm_set1_epi32(c[k]), ramp);
      hi[k] = _mm_add_epi32(lo[k], _mm_slli_epi32(step, 2));
      up[k] = _mm_set1_epi32(step_up[k]);
    }
  }
  // Lanes are inside when the sign bit of e0 | e1 | e2 is clear.
  uint32_t covered4() const { return ~uint32_t(sign_bits(lo)) & 0xfu; }
  uint32_t covered8() const { return ~uint32_t(sign_bits(lo) | sign_bits(hi) << 4) & 0xffu; }
  void next() {
    for (int k = 0; k < 3; ++k) lo[k] = _mm_add_epi32(lo[k], up[k]), hi[k] = _mm_add_epi32(hi[k], up[k]);
  }

 private:
  static int sign_bits(const __m128i (&v)[3]) {
    return _mm_movemask_ps(_mm_castsi128_ps(_mm_or_si128(_mm_or_si128(v[0], v[1]), v[2])));
  }
  __m128i lo[3], hi[3], up[3];
};
#else
class narrow_row {
 public:
  narrow_row(const int32_t (&c)[3], const int32_t (&s)[3], const int32_t (&step_up)[3]) {
    for (int k = 0; k < 3; ++k) {
      for (int i = 0; i < 8; ++i) v[k][i] = c[k] + i * s[k];
      up[k] = step_up[k];
    }
  }
  uint32_t covered4() const { return covered(4); }
  uint32_t covered8() const { return covered(8); }
  void next() {
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 8; ++i) v[k][i] += up[k];
  }

 private:
  uint32_t covered(int lanes) const {
    uint32_t m = 0;
    for (int i = 0; i < lanes; ++i) m |= uint32_t((v[0][i] | v[1][i] | v[2][i]) >= 0) << i;
    return m;
  }
  int32_t v[3][8], up[3];
};
#endif

// The edge functions of e in 32 bits at the centres of a row starting at (X, Y), grid units.
inline narrow_row narrow_row_at(const edge (&e)[3], int64_t X, int64_t Y) {
  int32_t c[3], s[3], up[3];
  for (int k = 0; k < 3; ++k) {
    c[k] = int32_t(e[k].at(X, Y));
    s[k] = int32_t(e[k].a * exact::unit);
    up[k] = int32_t(e[k].b * exact::unit);
  }
  return narrow_row(c, s, up);
}

// span(y, x_begin, x_end) for the covered centres of each row of the pixels [x0, x1) x [y0, y1)
// (non-empty, in the image, x1 - x0 <= 8), row at the centres of pixels x0 .. of row y0.
template <class Span>
void for_each_narrow_row_span(narrow_row row, int x0, int x1, int y0, int y1, Span& span) {
  const uint32_t lanes = (1u << (x1 - x0)) - 1;
  if (x1 - x0 <= 4) {
    for (int y = y0; y < y1; ++y, row.next())
      if (const uint32_t m = row.covered4() & lanes) span(y, x0 + lowest_bit(m), x0 + highest_bit(m) + 1);
  } else {
    for (int y = y0; y < y1; ++y, row.next())
      if (const uint32_t m = row.covered8() & lanes) span(y, x0 + lowest_bit(m), x0 + highest_bit(m) + 1);
  }
}

// span(y, x_begin, x_end) for the covered centres of each row of a narrow box b, clamped to the
// image.
template <class Span>
void for_each_narrow_span(const snapped_triangle& t, const pixel_box& b, int width, int height, Span& span) {
  constexpr int32_t centre = int32_t(exact::unit / 2);
  const int x0 = clamp_to_int(b.x0, 0, width), x1 = clamp_to_int(b.x1, 0, width);
  const int y0 = clamp_to_int(b.y0, 0, height), y1 = clamp_to_int(b.y1, 0, height);
  if (x0 >= x1 || y0 >= y1) return;
  edge e[3];
  make_edges(t, e);
  for_each_narrow_row_span(narrow_row_at(e, x0 * exact::unit + centre, y0 * exact::unit + centre), x0, x1, y0, y1,
                           span);
}

}  // namespace exact_detail

// One sample per pixel at its centre: span(y, x_begin, x_end) for each run of covered pixels
// [x_begin, x_end) of row y (a run never crosses an 8-pixel block boundary).
template <class Span>
void for_each_covered_span(const exact_triangle& t, int width, int height, Span&& span) {
  using exact_detail::edge;
  constexpr int32_t centre = int32_t(exact::unit / 2);
  for (int p = 0; p < t.part_count(); ++p) {
    const exact_detail::pixel_box box = exact_detail::pixel_box_of(t.part(p), centre, centre, centre, centre);
    if (exact_detail::is_narrow(box)) {
      exact_detail::for_each_narrow_span(t.part(p), box, width, height, span);
      continue;
    }
    exact_detail::for_each_block(
        t.part(p), box, centre, centre, centre, centre, width, height,
        [&](int x0, int x1, int y0, int y1) {
          for (int y = y0; y < y1; ++y) span(y, x0, x1);
        },
        [&](int x0, int x1, int y0, int y1, const edge(&e)[3]) {
          const int64_t X = x0 * exact::unit + centre, Y = y0 * exact::unit + centre;
          int64_t r0 = e[0].at(X, Y), r1 = e[1].at(X, Y), r2 = e[2].at(X, Y);
          const int64_t s0 = e[0].a * exact::unit, s1 = e[1].a * exact::unit, s2 = e[2].a * exact::unit;
          const int64_t t0 = e[0].b * exact::unit, t1 = e[1].b * exact::unit, t2 = e[2].b * exact::unit;
          for (int y = y0; y < y1; ++y, r0 += t0, r1 += t1, r2 += t2) {
            // A row meets a convex triangle in one run: its first and last pixel, without branches.
            int64_t e0 = r0, e1 = r1, e2 = r2;
            int first = x1, last = x0 - 1;
            for (int x = x0; x < x1; ++x, e0 += s0, e1 += s1, e2 += s2) {
              const bool in = (e0 | e1 | e2) >= 0;  // all three non-negative
              first = std::min(first, in ? x : x1);
              last = in ? x : last;
            }
            if (first <= last) span(y, first, last + 1);
          }
        });
  }
}

// One sample per pixel at its centre: pixel(x, y) for each covered pixel.
template <class Pixel>
void for_each_covered_pixel(const exact_triangle& t, int width, int height, Pixel&& pixel) {
  for_each_covered_span(t, width, height, [&](int y, int x0, int x1) {
    for (int x = x0; x < x1; ++x) pixel(x, y);
  });
}

// Every sample of a pattern: sample(x, y, s) for each covered sample s of pixel (x, y).
template <class Sample>
void for_each_covered_sample(const exact_triangle& t, const exact_samples& samples, int width, int height,
                             Sample&& sample) {
  using exact_detail::edge;
  const int n = samples.count();
  for (int p = 0; p < t.part_count(); ++p)
    exact_detail::for_each_block(
        t.part(p), exact_detail::pixel_box_of(t.part(p), samples.min_x, samples.max_x, samples.min_y, samples.max_y),
        samples.min_x, samples.max_x, samples.min_y, samples.max_y, width, height,
        [&](int x0, int x1, int y0, int y1) {
          for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x)
              for (int s = 0; s < n; ++s) sample(x, y, s);
        },
        [&](int x0, int x1, int y0, int y1, const edge(&e)[3]) {
          for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
              const int64_t X = x * exact::unit, Y = y * exact::unit;
              const int64_t e0 = e[0].at(X, Y), e1 = e[1].at(X, Y), e2 = e[2].at(X, Y);
              for (int s = 0; s < n; ++s) {
                const int64_t sx = samples.x[s], sy = samples.y[s];
                if (((e0 + e[0].a * sx + e[0].b * sy) | (e1 + e[1].a * sx + e[1].b * sy) |
                     (e2 + e[2].a * sx + e[2].b * sy)) >= 0)
                  sample(x, y, s);
              }
            }
        });
}

}  // namespace rst
