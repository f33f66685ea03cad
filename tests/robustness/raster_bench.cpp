// raster_bench: the exact core (framework/exact_raster.h) against a naive per-pixel loop in the
// course skeleton's style and against Mesa's llvmpipe on one thread, on (a) two triangles
// covering a 700 x 700 image and (b) 100 000 small triangles tiling it. Prints the median time of
// each over repeated runs and the ratios; docs/performance.md records the figures.
//
//   raster_bench [--runs N]
//
// Each renderer writes one colour per covered pixel into its own 700 x 700 RGBA image; the time
// is that of the drawing alone (for llvmpipe glDrawArrays + glFinish; clearing, uploading the
// vertices and compiling shaders are left out).
#include <Eigen/Dense>
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench_clock.h"
#include "exact_raster.h"
#include "random_meshes.h"
#ifdef KIT_HAVE_LLVMPIPE
#include "llvmpipe_renderer.h"
#endif

namespace {

constexpr int size = 700;
constexpr uint32_t colour = 0xff4080ffu;
using kit_test::screen_triangle;
using image = std::vector<uint32_t>;  // row y (+y up) at y * size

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

// The per-pixel work, the same for both renderers.
inline void write_pixel(image& img, int x, int y) { img[size_t(y) * size + x] = colour; }

void draw_exact(const std::vector<screen_triangle>& triangles, image& img) {
  for (const screen_triangle& t : triangles)
    rst::for_each_covered_pixel(rst::exact_triangle(t[0], t[1], t[2]), size, size,
                                [&](int x, int y) { write_pixel(img, x, y); });
}

// The course skeleton's way: float cross products per pixel centre over the bounding box.
bool inside_triangle(float x, float y, const Eigen::Vector3f* v) {
  const Eigen::Vector3f p(x, y, 0);
  const float c0 = (v[1] - v[0]).cross(p - v[0]).z();
  const float c1 = (v[2] - v[1]).cross(p - v[1]).z();
  const float c2 = (v[0] - v[2]).cross(p - v[2]).z();
  return (c0 > 0 && c1 > 0 && c2 > 0) || (c0 < 0 && c1 < 0 && c2 < 0);
}

void draw_naive(const std::vector<screen_triangle>& triangles, image& img) {
  for (const screen_triangle& t : triangles) {
    Eigen::Vector3f v[3];
    for (int k = 0; k < 3; ++k) v[k] = Eigen::Vector3f(float(t[k].x()), float(t[k].y()), 0);
    // The pixels the bounding box overlaps, [floor(min), ceil(max)): they hold every centre in it.
    const int x0 = std::max(0, int(std::floor(std::min({v[0].x(), v[1].x(), v[2].x()}))));
    const int x1 = std::min(size, int(std::ceil(std::max({v[0].x(), v[1].x(), v[2].x()}))));
    const int y0 = std::max(0, int(std::floor(std::min({v[0].y(), v[1].y(), v[2].y()}))));
    const int y1 = std::min(size, int(std::ceil(std::max({v[0].y(), v[1].y(), v[2].y()}))));
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x)
        if (inside_triangle(x + 0.5f, y + 0.5f, v)) write_pixel(img, x, y);
  }
}

// Median times of draw() over `runs` runs after one warm-up, the image cleared before each.
template <class Draw>
kit_test::bench_time time_draw(int runs, image& img, Draw&& draw) {
  std::vector<kit_test::bench_time> times;
  for (int i = 0; i <= runs; ++i) {
    std::fill(img.begin(), img.end(), 0u);
    const kit_test::bench_stopwatch watch;
    draw(img);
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
  std::printf("times in ms, median of each: wall clock / processor time of the process\n");
  std::printf("%-27s %15s %15s %15s %13s %16s\n", "scene", "exact", "naive", "llvmpipe", "naive/exact",
              "llvmpipe/exact");
  const struct {
    const char* name;
    std::vector<screen_triangle> triangles;
  } scenes[] = {{"(a) 2 triangles", two_triangles()}, {"(b) 100000 small triangles", small_triangles()}};
  auto pair = [](double wall, double cpu, const char* format) {
    char text[48];
    std::snprintf(text, sizeof text, format, wall, cpu);
    return std::string(text);
  };
  for (const auto& scene : scenes) {
    image exact(size_t(size) * size), naive(size_t(size) * size);
    const auto e = time_draw(runs, exact, [&](image& img) { draw_exact(scene.triangles, img); });
    const auto n = time_draw(runs, naive, [&](image& img) { draw_naive(scene.triangles, img); });
    std::string gl_text = "-", gl_ratio = "-";
#ifdef KIT_HAVE_LLVMPIPE
    if (gl) {
      const auto g = gl->time_draw(scene.triangles, runs);
      gl_text = pair(g.wall_ms, g.cpu_ms, "%.3f / %.3f");
      gl_ratio = pair(g.wall_ms / e.wall_ms, g.cpu_ms / e.cpu_ms, "%.2f / %.2f");
    }
#endif
    std::printf("%-27s %15s %15s %15s %13s %16s\n", scene.name, pair(e.wall_ms, e.cpu_ms, "%.3f / %.3f").c_str(),
                pair(n.wall_ms, n.cpu_ms, "%.3f / %.3f").c_str(), gl_text.c_str(),
                pair(n.wall_ms / e.wall_ms, n.cpu_ms / e.cpu_ms, "%.2f / %.2f").c_str(), gl_ratio.c_str());
    if (covered(exact) != long(size) * size)
      std::printf("  warning: the exact core covered %ld of %d pixels\n", covered(exact), size * size);
    if (covered(naive) != covered(exact))
      std::printf("  the naive loop covered %ld pixels (it drops samples exactly on edges)\n", covered(naive));
  }
  return 0;
}
