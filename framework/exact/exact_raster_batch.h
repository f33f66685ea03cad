#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>

#include "exact_raster.h"

// Exact coverage of a list of screen-space triangles, set up four at a time (docs/instructors/performance.md):
// the same pixels as rst::exact_triangle and for_each_covered_span one triangle after another
// (framework/exact/exact_raster.h, docs/instructors/robustness.md), visited in the same order. On x86-64 four
// triangles are validated, snapped and given their pixel box and 32-bit edge functions together,
// one per SSE2 lane; a triangle that does not take the narrow path (a box more than 8 pixels wide
// or 256 high, a vertex beyond the guard band, NaN or infinite) and the last few of the list
// take the one-triangle path, which also throws for NaN and infinite vertices.
namespace rst {

// Vertices in pixels, +y up (docs/students/conventions.md).
using screen_vertices = std::array<Eigen::Vector2d, 3>;

namespace exact_detail {

#if defined(__SSE2__)
// The low 32 bits of each lane's product, as SSE4.1's pmulld (exact when the product fits).
inline __m128i multiply_low(__m128i a, __m128i b) {
  const __m128i even = _mm_mul_epu32(a, b);
  const __m128i odd = _mm_mul_epu32(_mm_srli_epi64(a, 32), _mm_srli_epi64(b, 32));
  return _mm_unpacklo_epi32(_mm_shuffle_epi32(even, _MM_SHUFFLE(0, 0, 2, 0)),
                            _mm_shuffle_epi32(odd, _MM_SHUFFLE(0, 0, 2, 0)));
}

inline __m128i select(__m128i mask, __m128i if_set, __m128i if_clear) {
  return _mm_or_si128(_mm_and_si128(mask, if_set), _mm_andnot_si128(mask, if_clear));
}

// Rows 0..3 of a 4 x 4 matrix of 32-bit lanes become its columns.
inline void transpose(__m128i& r0, __m128i& r1, __m128i& r2, __m128i& r3) {
  const __m128i a = _mm_unpacklo_epi32(r0, r1), b = _mm_unpacklo_epi32(r2, r3);
  const __m128i c = _mm_unpackhi_epi32(r0, r1), d = _mm_unpackhi_epi32(r2, r3);
  r0 = _mm_unpacklo_epi64(a, b), r1 = _mm_unpackhi_epi64(a, b);
  r2 = _mm_unpacklo_epi64(c, d), r3 = _mm_unpackhi_epi64(c, d);
}

// Four triangles set up for the narrow path, lane i for triangle i. A lane that is not `narrow`
// takes the one-triangle path; a narrow lane that is not `drawn` covers nothing in the image.
struct narrow_batch {
  alignas(16) int32_t c[3][4], s[3][4], up[3][4];
  alignas(16) int32_t x0[4], x1[4], y0[4], y1[4];
  int narrow = 0, drawn = 0;  // bit i for lane i
};

// One triangle's snapped vertices (x, y in the low two 32-bit lanes of v[k]), bounds and whether
// every coordinate is within the guard band, |x| <= 2^21 (false for NaN and infinities), as
// exact_triangle tests it.
struct snapped_lane {
  __m128i v[3], lo, hi;
  bool in_band;
};

inline snapped_lane snap_lane(const screen_vertices& t) {
  const __m128d scale = _mm_set1_pd(double(exact::unit)), round = _mm_set1_pd(exact::round_constant);
  const __m128d magnitude = _mm_castsi128_pd(_mm_set1_epi64x(INT64_MAX));
  const __m128d band = _mm_set1_pd(exact::guard_band * double(exact::unit));
  snapped_lane out;
  __m128d r[3], ok = _mm_castsi128_pd(_mm_set1_epi32(-1));
  for (int k = 0; k < 3; ++k) {
    const __m128d p = _mm_mul_pd(_mm_loadu_pd(t[k].data()), scale);  // exact: a power of two
    ok = _mm_and_pd(ok, _mm_cmple_pd(_mm_and_pd(p, magnitude), band));
    r[k] = _mm_sub_pd(_mm_add_pd(p, round), round);  // exact::snap
    out.v[k] = _mm_cvtpd_epi32(r[k]);
  }
  out.lo = _mm_cvtpd_epi32(_mm_min_pd(_mm_min_pd(r[0], r[1]), r[2]));
  out.hi = _mm_cvtpd_epi32(_mm_max_pd(_mm_max_pd(r[0], r[1]), r[2]));
  out.in_band = _mm_movemask_pd(ok) == 3;
  return out;
}

// Validation, snapping, the pixel box, orientation and the edge functions at the first row of
// triangles t[0..3], as the one-triangle path computes them (exact_triangle, pixel_box_of,
// make_edges, narrow_row_at): the narrow bound keeps every value used below 2^31.
inline void set_up_narrow_batch(const screen_vertices* t, int width, int height, narrow_batch& out) {
  const snapped_lane l[4] = {snap_lane(t[0]), snap_lane(t[1]), snap_lane(t[2]), snap_lane(t[3])};
  __m128i x0 = _mm_unpacklo_epi64(l[0].v[0], l[0].v[1]), y0 = _mm_unpacklo_epi64(l[1].v[0], l[1].v[1]);
  __m128i x1 = _mm_unpacklo_epi64(l[2].v[0], l[2].v[1]), y1 = _mm_unpacklo_epi64(l[3].v[0], l[3].v[1]);
  transpose(x0, y0, x1, y1);
  __m128i x2 = _mm_unpacklo_epi64(l[0].v[2], l[0].lo), y2 = _mm_unpacklo_epi64(l[1].v[2], l[1].lo);
  __m128i lo_x = _mm_unpacklo_epi64(l[2].v[2], l[2].lo), lo_y = _mm_unpacklo_epi64(l[3].v[2], l[3].lo);
  transpose(x2, y2, lo_x, lo_y);
  const __m128i h01 = _mm_unpacklo_epi32(l[0].hi, l[1].hi), h23 = _mm_unpacklo_epi32(l[2].hi, l[3].hi);
  const __m128i hi_x = _mm_unpacklo_epi64(h01, h23), hi_y = _mm_unpackhi_epi64(h01, h23);

  // pixel_box_of at the centres: [-floor((128 - lo) / 256), floor((hi - 128) / 256) + 1).
  const __m128i centre = _mm_set1_epi32(int32_t(exact::unit / 2)), one = _mm_set1_epi32(1), zero = _mm_setzero_si128();
  const __m128i bx0 = _mm_sub_epi32(zero, _mm_srai_epi32(_mm_sub_epi32(centre, lo_x), exact::subpixel_bits));
  const __m128i bx1 = _mm_add_epi32(_mm_srai_epi32(_mm_sub_epi32(hi_x, centre), exact::subpixel_bits), one);
  const __m128i by0 = _mm_sub_epi32(zero, _mm_srai_epi32(_mm_sub_epi32(centre, lo_y), exact::subpixel_bits));
  const __m128i by1 = _mm_add_epi32(_mm_srai_epi32(_mm_sub_epi32(hi_y, centre), exact::subpixel_bits), one);
  const __m128i wide = _mm_or_si128(_mm_cmpgt_epi32(_mm_sub_epi32(bx1, bx0), _mm_set1_epi32(narrow_width)),
                                    _mm_cmpgt_epi32(_mm_sub_epi32(by1, by0), _mm_set1_epi32(narrow_height)));
  int in_band = 0;
  for (int i = 0; i < 4; ++i) in_band |= int(l[i].in_band) << i;
  out.narrow = in_band & ~_mm_movemask_ps(_mm_castsi128_ps(wide));

  // Clamped to the image.
  const __m128i w = _mm_set1_epi32(width), h = _mm_set1_epi32(height);
  const __m128i cx0 = _mm_and_si128(bx0, _mm_cmpgt_epi32(bx0, zero)),
                cy0 = _mm_and_si128(by0, _mm_cmpgt_epi32(by0, zero));
  const __m128i cx1 = select(_mm_cmpgt_epi32(bx1, w), w, bx1), cy1 = select(_mm_cmpgt_epi32(by1, h), h, by1);

  // Twice the area; clockwise triangles swap vertices 1 and 2.
  const __m128i area = _mm_sub_epi32(multiply_low(_mm_sub_epi32(x1, x0), _mm_sub_epi32(y2, y0)),
                                     multiply_low(_mm_sub_epi32(x2, x0), _mm_sub_epi32(y1, y0)));
  const __m128i clockwise = _mm_srai_epi32(area, 31);
  const __m128i swap_x = _mm_and_si128(_mm_xor_si128(x1, x2), clockwise);
  const __m128i swap_y = _mm_and_si128(_mm_xor_si128(y1, y2), clockwise);
  x1 = _mm_xor_si128(x1, swap_x), x2 = _mm_xor_si128(x2, swap_x);
  y1 = _mm_xor_si128(y1, swap_y), y2 = _mm_xor_si128(y2, swap_y);
  const __m128i covers = _mm_andnot_si128(_mm_cmpeq_epi32(area, zero),
                                          _mm_and_si128(_mm_cmplt_epi32(cx0, cx1), _mm_cmplt_epi32(cy0, cy1)));
  out.drawn = _mm_movemask_ps(_mm_castsi128_ps(covers));

  // make_edges and narrow_row_at at the centre of the clamped box's first pixel.
  const __m128i X = _mm_add_epi32(_mm_slli_epi32(cx0, exact::subpixel_bits), centre);
  const __m128i Y = _mm_add_epi32(_mm_slli_epi32(cy0, exact::subpixel_bits), centre);
  const __m128i vx[3] = {x0, x1, x2}, vy[3] = {y0, y1, y2};
  for (int k = 0; k < 3; ++k) {
    const int j = (k + 1) % 3;
    const __m128i dx = _mm_sub_epi32(vx[j], vx[k]), dy = _mm_sub_epi32(vy[j], vy[k]);
    // A top or left edge: dy < 0, or dy == 0 and dx < 0; the others have bias -1.
    const __m128i top_left =
        _mm_or_si128(_mm_cmplt_epi32(dy, zero), _mm_and_si128(_mm_cmpeq_epi32(dy, zero), _mm_cmplt_epi32(dx, zero)));
    const __m128i a = _mm_sub_epi32(zero, dy);
    const __m128i c = _mm_add_epi32(
        _mm_add_epi32(multiply_low(a, _mm_sub_epi32(X, vx[k])), multiply_low(dx, _mm_sub_epi32(Y, vy[k]))),
        _mm_andnot_si128(top_left, _mm_set1_epi32(-1)));
    _mm_store_si128(reinterpret_cast<__m128i*>(out.c[k]), c);
    _mm_store_si128(reinterpret_cast<__m128i*>(out.s[k]), _mm_slli_epi32(a, exact::subpixel_bits));
    _mm_store_si128(reinterpret_cast<__m128i*>(out.up[k]), _mm_slli_epi32(dx, exact::subpixel_bits));
  }
  _mm_store_si128(reinterpret_cast<__m128i*>(out.x0), cx0);
  _mm_store_si128(reinterpret_cast<__m128i*>(out.x1), cx1);
  _mm_store_si128(reinterpret_cast<__m128i*>(out.y0), cy0);
  _mm_store_si128(reinterpret_cast<__m128i*>(out.y1), cy1);
}
#endif

}  // namespace exact_detail

// span(i, y, x_begin, x_end) for each run of covered pixel centres [x_begin, x_end) of row y of
// triangles[i], i = 0 .. count - 1 in order: the runs for_each_covered_span(exact_triangle(...))
// gives each triangle. Throws std::invalid_argument at a triangle with a NaN or infinite vertex,
// after the triangles before it were visited.
template <class Span>
void for_each_covered_span(const screen_vertices* triangles, size_t count, int width, int height, Span&& span) {
  size_t i = 0;
  auto one = [&](size_t n) {
    const screen_vertices& t = triangles[n];
    for_each_covered_span(exact_triangle(t[0], t[1], t[2]), width, height,
                          [&](int y, int x0, int x1) { span(n, y, x0, x1); });
  };
#if defined(__SSE2__)
  exact_detail::narrow_batch b;
  for (; i + 4 <= count; i += 4) {
    exact_detail::set_up_narrow_batch(triangles + i, width, height, b);
    for (int lane = 0; lane < 4; ++lane) {
      const size_t n = i + size_t(lane);
      if (!(b.narrow >> lane & 1)) {
        one(n);
        continue;
      }
      if (!(b.drawn >> lane & 1)) continue;
      const int32_t c[3] = {b.c[0][lane], b.c[1][lane], b.c[2][lane]};
      const int32_t s[3] = {b.s[0][lane], b.s[1][lane], b.s[2][lane]};
      const int32_t up[3] = {b.up[0][lane], b.up[1][lane], b.up[2][lane]};
      auto row_span = [&](int y, int x0, int x1) { span(n, y, x0, x1); };
      exact_detail::for_each_narrow_row_span(exact_detail::narrow_row(c, s, up), b.x0[lane], b.x1[lane], b.y0[lane],
                                             b.y1[lane], row_span);
    }
  }
#endif
  for (; i < count; ++i) one(i);
}

// pixel(i, x, y) for each covered pixel of triangles[i], i = 0 .. count - 1 in order.
template <class Pixel>
void for_each_covered_pixel(const screen_vertices* triangles, size_t count, int width, int height, Pixel&& pixel) {
  for_each_covered_span(triangles, count, width, height, [&](size_t i, int y, int x0, int x1) {
    for (int x = x0; x < x1; ++x) pixel(i, x, y);
  });
}

}  // namespace rst
