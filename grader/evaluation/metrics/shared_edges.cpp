#include "evaluation/metrics/shared_edges.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace grader {

namespace {

using point = std::pair<double, double>;

double side(const point& a, const point& b, const Eigen::Vector3d& c) {
  return (b.first - a.first) * (c.y() - a.second) - (b.second - a.second) * (c.x() - a.first);
}

// shared[t * 3 + k]: edge v[k] -> v[k + 1] of triangle t is shared as the header says.
std::vector<bool> shared_edges(const std::vector<screen_triangle>& triangles) {
  struct use {
    size_t triangle;
    int edge;
    double side;  // of the third vertex, seen along the edge from its smaller end point
  };
  std::map<std::pair<point, point>, std::vector<use>> edges;
  for (size_t t = 0; t < triangles.size(); ++t) {
    const screen_triangle& tri = triangles[t];
    if (!(tri.signed_area() != 0 && std::isfinite(tri.signed_area()))) continue;
    for (int k = 0; k < 3; ++k) {
      point a{tri.v[k].x(), tri.v[k].y()}, b{tri.v[(k + 1) % 3].x(), tri.v[(k + 1) % 3].y()};
      if (b < a) std::swap(a, b);
      edges[{a, b}].push_back({t, k, side(a, b, tri.v[(k + 2) % 3])});
    }
  }
  std::vector<bool> shared(triangles.size() * 3, false);
  for (const auto& [key, uses] : edges) {
    if (uses.size() != 2 || uses[0].triangle == uses[1].triangle) continue;
    if (!((uses[0].side > 0 && uses[1].side < 0) || (uses[0].side < 0 && uses[1].side > 0))) continue;
    for (const use& u : uses) shared[u.triangle * 3 + u.edge] = true;
  }
  return shared;
}

bool black(const float* c) { return std::max({c[0], c[1], c[2]}) <= 0.5f; }

}  // namespace

std::vector<unsigned char> shared_edge_pixels(const std::vector<screen_triangle>& triangles, int width, int height,
                                              double ambiguous_distance) {
  const std::vector<bool> shared = shared_edges(triangles);
  // 1: near a shared edge; 2: near another edge, or inside a triangle away from its edges.
  std::vector<unsigned char> state(size_t(width) * height, 0);
  for (size_t t = 0; t < triangles.size(); ++t) {
    const screen_triangle& tri = triangles[t];
    const double pad = ambiguous_distance + 1;
    auto range = [&](int axis, int size) {
      const double lo = std::min({tri.v[0][axis], tri.v[1][axis], tri.v[2][axis]}) - pad;
      const double hi = std::max({tri.v[0][axis], tri.v[1][axis], tri.v[2][axis]}) + pad;
      return std::pair<int, int>(int(std::clamp(std::floor(lo), 0.0, double(size))),
                                 int(std::clamp(std::ceil(hi), 0.0, double(size))));
    };
    const auto [x0, x1] = range(0, width);
    const auto [y0, y1] = range(1, height);
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const double sx = x + 0.5, sy = y + 0.5;
        bool near_shared = false, near_other = false;
        for (int k = 0; k < 3; ++k) {
          if (segment_distance(tri.v[k], tri.v[(k + 1) % 3], sx, sy) > ambiguous_distance) continue;
          (shared[t * 3 + k] ? near_shared : near_other) = true;
        }
        const unsigned char here = near_other ? 2 : near_shared ? 1 : tri.inside(sx, sy) ? 2 : 0;
        unsigned char& s = state[size_t(y) * width + x];
        s = std::max(s, here);
      }
  }
  for (unsigned char& s : state) s = s == 1;
  return state;
}

namespace {

// "(12, 7) by triangles 3 and 17, (13, 7) by ...": at most `most` of them.
std::string pixel_examples(const std::vector<size_t>& pixels, const image_data& yours, bool with_triangles,
                           size_t most = 4) {
  std::string out;
  for (size_t i = 0; i < pixels.size() && i < most; ++i) {
    const int x = int(pixels[i] % yours.width), y = int(pixels[i] / yours.width);
    out += (i ? ", " : "") + fmt::format("({}, {})", x, y);
    if (!with_triangles) continue;
    const float* c = &yours.writes[yours.index(x, y) * 3];
    out += fmt::format(" by triangles {} and {}", int(c[1]), int(c[2]));
    if (c[0] > 2) out += fmt::format(" ({} in all)", int(c[0]));
  }
  if (pixels.size() > most) out += ", ...";
  return out;
}

}  // namespace

shared_edge_outcome check_shared_edges(const std::vector<unsigned char>& on_shared_edge, const image_data& yours,
                                       double tolerance, bool rest_right, bool reference_inside_test, pixel_report& report) {
  shared_edge_outcome out;
  const int w = yours.width, h = yours.height;
  const bool counted = yours.writes.size() == size_t(w) * h * 3;
  std::vector<size_t> dropped, doubled;  // y * w + x, +y up
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!on_shared_edge[size_t(y) * w + x]) continue;
      ++out.pixels;
      // Claimed by how many triangles: the driver's count, each triangle's draw compared with the
      // buffers before it (not the picture alone, which shows only the last of them).
      const float drawn = counted ? yours.writes[yours.index(x, y) * 3] : (black(yours.rgb(x, y)) ? 0.0f : 1.0f);
      if (!(drawn >= 1)) {
        dropped.push_back(size_t(y) * w + x);
      } else if (drawn >= 2) {
        doubled.push_back(size_t(y) * w + x);
      }
    }
  out.dropped = int(dropped.size());
  out.doubled = int(doubled.size());
  const double allowed = tolerance * out.pixels;
  out.summary = fmt::format(
      "{} pixels on edges shared by two triangles (each must be drawn exactly once; up to {:.0f}% of them may be "
      "dropped, and up to {:.0f}% drawn twice): {} dropped, {} drawn twice",
      out.pixels, tolerance * 100, tolerance * 100, out.dropped, out.doubled);
  // Whose inside test decided the ties: the submission's insideTriangle, or, when the test links
  // the reference's, the rasterizer's own test of the pixels (nothing else decides a tie only).
  const std::string whose = reference_inside_test
                                ? "your rasterize_triangle's own inside test (this test links the reference's "
                                  "insideTriangle, which follows the top-left rule)"
                                : "your inside test";
  if (out.dropped > allowed) {
    out.errors += out.dropped;
    for (size_t p : dropped) {
      if (report.status[p] == pixel_status::not_counted) --report.not_counted;
      report.status[p] = pixel_status::missing;
      ++report.missing;
    }
    out.details += fmt::format("  pixels on shared edges dropped ({} of {}), drawn by neither triangle, e.g. {}",
                               out.dropped, out.pixels, pixel_examples(dropped, yours, false));
    out.details += rest_right ? ": " + whose +
                                    " is strict on every edge, so a pixel centre exactly on an edge between two "
                                    "triangles is in neither; use the top-left rule, or >= on left and top edges.\n"
                              : ".\n";
  }
  if (out.doubled > allowed) {
    out.errors += out.doubled;
    report.drawn_twice += out.doubled;
    out.details += fmt::format("  pixels on shared edges drawn twice ({} of {}), e.g. {} (triangles numbered from 0 "
                               "in the test's order)",
                               out.doubled, out.pixels, pixel_examples(doubled, yours, counted));
    out.details += rest_right ? ": " + whose +
                                    " includes every edge (>= 0), so a pixel centre exactly on an edge between two "
                                    "triangles is in both; use the top-left rule, or > on right and bottom edges.\n"
                              : ".\n";
  }
  return out;
}

}  // namespace grader
