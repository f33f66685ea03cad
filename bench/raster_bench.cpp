// raster_bench: the exact core (framework/exact/exact_raster.h) against a naive per-pixel loop in the
// course skeleton's style and against Mesa's llvmpipe on one thread, on (a) two triangles
// covering a 700 x 700 image and (b) 100 000 small triangles tiling it. Prints the median time of
// each over repeated runs and the ratios; docs/instructors/performance.md records the figures.
//
//   raster_bench [--runs N]
//
// Two kinds of work per scene:
//   coverage    each renderer writes one colour per covered pixel into its own 700 x 700 RGBA
//               image;
//   depth test  as A2's rasterizer: each covered pixel's depth is interpolated and tested against
//               a depth buffer (cleared to the far end), and the colour and depth written where it
//               passes. The naive loop does it the course skeleton's way (barycentric coordinates
//               from scratch at every covered pixel, then the w_reciprocal correction); the exact
//               core sets up the depth plane once per triangle; llvmpipe uses GL_LESS against a
//               16-bit depth buffer.
// The time is that of the drawing alone (for llvmpipe glDrawArrays + glFinish; clearing,
// uploading the vertices and compiling shaders are left out).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "barycentric.h"
#include "bench_clock.h"
#include "exact_raster.h"
#include "exact_raster_batch.h"
#include "random_meshes.h"
#ifdef KIT_HAVE_LLVMPIPE
#include "llvmpipe_renderer.h"
#endif

namespace {

constexpr int size = 700;
constexpr uint32_t colour = 0xff4080ffu;
using kit_test::screen_triangle;
using kit_test::vertex_depths;
using image = std::vector<uint32_t>;  // row y (+y up) at y * size
using depth_image = std::vector<float>;  // the same indexing; empty for the coverage work

std::vector<screen_triangle> two_triangles() {
  return {{Eigen::Vector2d(0, 0), Eigen::Vector2d(size, 0), Eigen::Vector2d(size, size)},
          {Eigen::Vector2d(0, 0), Eigen::Vector2d(size, size), Eigen::Vector2d(0, size)}};
}

// 250 x 200 cells of 2.8 x 3.5 pixels, two triangles each: 100 000 triangles.
std::vector<screen_triangle> small_triangles() {
  const int nx = 250, ny = 200;
  auto at = [&](int i, int j) { return Eigen::Vector2d(double(size) * i / nx, double(size) * j / ny); };
  std::vector<screen_triangle> out;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      out.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      out.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return out;
}

// A smooth depth field in [0.25, 0.75]: every triangle of (b) gets a plane of its own.
float depth_at(const Eigen::Vector2d& p) {
  return float(0.5 + 0.25 * std::sin(p.x() * 0.011) * std::cos(p.y() * 0.017));
}

std::vector<vertex_depths> depths_of(const std::vector<screen_triangle>& triangles) {
  std::vector<vertex_depths> out;
  for (const screen_triangle& t : triangles) out.push_back({depth_at(t[0]), depth_at(t[1]), depth_at(t[2])});
  return out;
}

// The per-pixel work, the same for both renderers.
inline void write_pixel(image& img, int x, int y) { img[size_t(y) * size + x] = colour; }
// Without a branch, so that a compiler can vectorise a loop over a span.
inline void test_and_write(image& img, depth_image& depth, int x, int y, float z) {
  const size_t i = size_t(y) * size + x;
  const bool nearer = z < depth[i];
  depth[i] = nearer ? z : depth[i];
  img[i] = nearer ? colour : img[i];
}

// Depth over a triangle as the plane z = z0 + dzdx * (x - x0) + dzdy * (y - y0) through its
// vertices (flat for a degenerate one, which covers nothing).
struct depth_plane {
  depth_plane(const screen_triangle& t, const vertex_depths& z)
      : x0(float(t[0].x())), y0(float(t[0].y())), z0(z[0]) {
    const float e1x = float(t[1].x()) - x0, e1y = float(t[1].y()) - y0;
    const float e2x = float(t[2].x()) - x0, e2y = float(t[2].y()) - y0;
    const float det = e1x * e2y - e2x * e1y, dz1 = z[1] - z[0], dz2 = z[2] - z[0];
    const float inverse = det != 0 ? 1.0f / det : 0.0f;
    dzdx = (dz1 * e2y - dz2 * e1y) * inverse;
    dzdy = (e1x * dz2 - e2x * dz1) * inverse;
  }
  float at(float x, float y) const { return z0 + dzdx * (x - x0) + dzdy * (y - y0); }
  float x0, y0, z0, dzdx, dzdy;
};

// The list's triangles set up four at a time (framework/exact/exact_raster_batch.h).
void draw_exact(const std::vector<screen_triangle>& triangles, image& img) {
  rst::for_each_covered_pixel(triangles.data(), triangles.size(), size, size,
                              [&](size_t, int x, int y) { write_pixel(img, x, y); });
}

void draw_exact(const std::vector<screen_triangle>& triangles, const std::vector<vertex_depths>& depths, image& img,
                depth_image& depth) {
  if (triangles.empty()) return;
  // Each triangle's plane is set up at its first span.
  size_t current = 0;
  depth_plane plane(triangles[0], depths[0]);
  rst::for_each_covered_span(triangles.data(), triangles.size(), size, size, [&](size_t i, int y, int x0, int x1) {
    if (i != current) plane = depth_plane(triangles[i], depths[i]), current = i;
    // Locals, which the stores into the buffers cannot alias: the loop stays vectorised.
    const float z = plane.at(float(x0) + 0.5f, float(y) + 0.5f), dzdx = plane.dzdx;
    for (int x = x0; x < x1; ++x) test_and_write(img, depth, x, y, z + dzdx * float(x - x0));
  });
}

// The course skeleton's way: float cross products per pixel centre over the bounding box. Inlined
// by force, as it is when only one loop calls it: the naive loop gets the compiler's best.
[[gnu::always_inline]] inline bool inside_triangle(float x, float y, const Eigen::Vector3f* v) {
  const Eigen::Vector3f p(x, y, 0);
  const float c0 = (v[1] - v[0]).cross(p - v[0]).z();
  const float c1 = (v[2] - v[1]).cross(p - v[1]).z();
  const float c2 = (v[0] - v[2]).cross(p - v[2]).z();
  return (c0 > 0 && c1 > 0 && c2 > 0) || (c0 < 0 && c1 < 0 && c2 < 0);
}

// The pixels the bounding box overlaps, [x0, x1) x [y0, y1) from floor(min) to ceil(max): they hold
// every centre in it.
struct pixel_box {
  explicit pixel_box(const Eigen::Vector3f* v)
      : x0(std::max(0, int(std::floor(std::min({v[0].x(), v[1].x(), v[2].x()}))))),
        x1(std::min(size, int(std::ceil(std::max({v[0].x(), v[1].x(), v[2].x()}))))),
        y0(std::max(0, int(std::floor(std::min({v[0].y(), v[1].y(), v[2].y()}))))),
        y1(std::min(size, int(std::ceil(std::max({v[0].y(), v[1].y(), v[2].y()}))))) {}
  int x0, x1, y0, y1;
};

void draw_naive(const std::vector<screen_triangle>& triangles, image& img) {
  for (const screen_triangle& t : triangles) {
    Eigen::Vector3f v[3];
    for (int k = 0; k < 3; ++k) v[k] = Eigen::Vector3f(float(t[k].x()), float(t[k].y()), 0);
    const pixel_box box(v);
    for (int y = box.y0; y < box.y1; ++y)
      for (int x = box.x0; x < box.x1; ++x)
        if (inside_triangle(x + 0.5f, y + 0.5f, v)) write_pixel(img, x, y);
  }
}

// The depth at (x, y) the course skeleton's way: barycentric coordinates from scratch
// (computeBarycentric2D), then the w_reciprocal correction with the w = 1 of screen space.
[[gnu::always_inline]] inline float course_depth(float x, float y, const Eigen::Vector3f* v) {
  const float w[3] = {1, 1, 1};
  const auto [alpha, beta, gamma] = computeBarycentric2D(x, y, v);
  const float w_reciprocal = 1.0f / (alpha / w[0] + beta / w[1] + gamma / w[2]);
  return (alpha * v[0].z() / w[0] + beta * v[1].z() / w[1] + gamma * v[2].z() / w[2]) * w_reciprocal;
}

void draw_naive(const std::vector<screen_triangle>& triangles, const std::vector<vertex_depths>& depths, image& img,
                depth_image& depth) {
  for (size_t i = 0; i < triangles.size(); ++i) {
    const screen_triangle& t = triangles[i];
    Eigen::Vector3f v[3];
    for (int k = 0; k < 3; ++k) v[k] = Eigen::Vector3f(float(t[k].x()), float(t[k].y()), depths[i][k]);
    const pixel_box box(v);
    for (int y = box.y0; y < box.y1; ++y)
      for (int x = box.x0; x < box.x1; ++x) {
        if (!inside_triangle(x + 0.5f, y + 0.5f, v)) continue;
        test_and_write(img, depth, x, y, course_depth(x + 0.5f, y + 0.5f, v));
      }
  }
}

// The course skeleton's loop as students write it: the box from floor(min) to ceil(max) inclusive
// (a row and a column more than can hold a covered centre), insideTriangle an ordinary function
// left to the compiler; with the depth test, course_depth at every covered pixel.
bool insideTriangle(float x, float y, const Eigen::Vector3f* v) { return inside_triangle(x, y, v); }

void draw_course_loop(const std::vector<screen_triangle>& triangles, const std::vector<vertex_depths>* depths,
                      image& img, depth_image& depth) {
  for (size_t i = 0; i < triangles.size(); ++i) {
    const screen_triangle& t = triangles[i];
    Eigen::Vector3f v[3];
    for (int k = 0; k < 3; ++k) v[k] = Eigen::Vector3f(float(t[k].x()), float(t[k].y()), depths ? (*depths)[i][k] : 0);
    const int min_x = std::max(0, int(std::floor(std::min({v[0].x(), v[1].x(), v[2].x()}))));
    const int max_x = std::min(size - 1, int(std::ceil(std::max({v[0].x(), v[1].x(), v[2].x()}))));
    const int min_y = std::max(0, int(std::floor(std::min({v[0].y(), v[1].y(), v[2].y()}))));
    const int max_y = std::min(size - 1, int(std::ceil(std::max({v[0].y(), v[1].y(), v[2].y()}))));
    for (int x = min_x; x <= max_x; ++x)
      for (int y = min_y; y <= max_y; ++y) {
        if (!insideTriangle(x + 0.5f, y + 0.5f, v)) continue;
        if (depths)
          test_and_write(img, depth, x, y, course_depth(x + 0.5f, y + 0.5f, v));
        else
          write_pixel(img, x, y);
      }
  }
}

// Median times of draw() over `runs` runs after one warm-up, the image (and the depth buffer, to
// the far end) cleared before each. Never inlined, so that each renderer's code is compiled on its
// own and does not change with what main inlines of the others.
template <class Draw>
[[gnu::noinline]] kit_test::bench_time time_draw(int runs, image& img, depth_image& depth, Draw&& draw) {
  std::vector<kit_test::bench_time> times;
  for (int i = 0; i <= runs; ++i) {
    std::fill(img.begin(), img.end(), 0u);
    std::fill(depth.begin(), depth.end(), std::numeric_limits<float>::infinity());
    const kit_test::bench_stopwatch watch;
    draw();
    if (i > 0) times.push_back(watch.elapsed());
  }
  return kit_test::median(times);
}

long covered(const image& img) { return long(std::count(img.begin(), img.end(), colour)); }

}  // namespace

int main(int argc, char** argv) {
  int runs = 21;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc && std::atoi(argv[i + 1]) > 0) {
      runs = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: raster_bench [--runs N]\n");
      return 2;
    }
  }
  // Before Mesa reads it, when the EGL display is opened.
  setenv("LP_NUM_THREADS", "1", 1);
  std::string llvmpipe_status = "not built (EGL or OpenGL ES 2 was not found when configuring)";
#ifdef KIT_HAVE_LLVMPIPE
  auto gl = kit_test::llvmpipe_renderer::open(size, size, 0, llvmpipe_status);
  if (gl) llvmpipe_status = gl->renderer_name() + ", LP_NUM_THREADS=1";
#endif
  std::printf("raster_bench: %dx%d image, median of %d runs; llvmpipe: %s\n", size, size, runs,
              llvmpipe_status.c_str());
  std::printf("times in ms, median of each: wall clock / processor time of the process; ratios of processor times\n");
  std::printf("%-34s %15s %15s %15s %15s %7s %7s %9s\n", "scene", "exact", "naive", "course loop", "llvmpipe",
              "naive/", "course/", "llvmpipe/");
  std::printf("%-34s %15s %15s %15s %15s %7s %7s %9s\n", "", "", "", "", "", "exact", "exact", "exact");
  const struct {
    const char* name;
    std::vector<screen_triangle> triangles;
  } scenes[] = {{"(a) 2 triangles", two_triangles()}, {"(b) 100000 small triangles", small_triangles()}};
  auto times = [](const kit_test::bench_time& t) {
    char text[48];
    std::snprintf(text, sizeof text, "%.3f / %.3f", t.wall_ms, t.cpu_ms);
    return std::string(text);
  };
  auto ratio = [](double a, double b) {
    char text[24];
    std::snprintf(text, sizeof text, "%.2f", a / b);
    return std::string(text);
  };
  for (const auto& scene : scenes) {
    const std::vector<vertex_depths> depths = depths_of(scene.triangles);
    for (const bool depth_test : {false, true}) {
      const size_t pixels = size_t(size) * size;
      image exact(pixels), naive(pixels), course(pixels);
      depth_image exact_depth(depth_test ? pixels : 0), naive_depth(depth_test ? pixels : 0),
          course_depth(depth_test ? pixels : 0);
      const auto e = time_draw(runs, exact, exact_depth, [&] {
        depth_test ? draw_exact(scene.triangles, depths, exact, exact_depth) : draw_exact(scene.triangles, exact);
      });
      const auto n = time_draw(runs, naive, naive_depth, [&] {
        depth_test ? draw_naive(scene.triangles, depths, naive, naive_depth) : draw_naive(scene.triangles, naive);
      });
      const auto c = time_draw(runs, course, course_depth, [&] {
        draw_course_loop(scene.triangles, depth_test ? &depths : nullptr, course, course_depth);
      });
      std::string gl_text = "-", gl_ratio = "-";
#ifdef KIT_HAVE_LLVMPIPE
      if (gl) {
        const auto g = gl->time_draw(scene.triangles, runs, depth_test ? &depths : nullptr);
        gl_text = times(g);
        gl_ratio = ratio(g.cpu_ms, e.cpu_ms);
      }
#endif
      const std::string name = std::string(scene.name) + (depth_test ? ", depth test" : ", coverage");
      std::printf("%-34s %15s %15s %15s %15s %7s %7s %9s\n", name.c_str(), times(e).c_str(), times(n).c_str(),
                  times(c).c_str(), gl_text.c_str(), ratio(n.cpu_ms, e.cpu_ms).c_str(),
                  ratio(c.cpu_ms, e.cpu_ms).c_str(), gl_ratio.c_str());
      if (covered(exact) != long(pixels))
        std::printf("  warning: the exact core covered %ld of %zu pixels\n", covered(exact), pixels);
      if (covered(naive) != covered(exact) || covered(course) != covered(exact))
        std::printf("  the naive loop covered %ld pixels, the course loop %ld (both drop samples exactly on edges)\n",
                    covered(naive), covered(course));
    }
  }
  return 0;
}
