// The exact core (framework/exact/exact_raster.h) against Mesa's llvmpipe, pixel for pixel: thousands
// of random triangles and hundreds of triangulated meshes with vertices on the 1/256-pixel grid
// (so that snapping rounds nothing and no rounding tie arises), many with vertices and edges on
// pixel centres (where the fill rule decides). Prints the pixels compared and the mismatches;
// passes with zero mismatches. Exit status 77 (CTest's SKIP_RETURN_CODE) when EGL or llvmpipe is
// not available, with the reason.
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "llvmpipe_renderer.h"
#include "overdraw.h"
#include "random_meshes.h"

namespace {

// The image, and the framebuffer's margin around it (llvmpipe clips what leaves its viewport):
// 256 x 256 in all, a power of two, so that the viewport transform is exact.
constexpr int width = 128, height = 128, margin = 64;

struct tally {
  long pixels = 0, covered = 0, mismatches = 0;
  int triangles = 0, draws = 0;
};

// Both counts of one batch of triangles; prints the first differing batch.
void compare(kit_test::llvmpipe_renderer& gl, const std::vector<kit_test::screen_triangle>& batch,
             const char* what, tally& t) {
  kit_test::overdraw exact(width, height);
  for (const auto& tri : batch) exact.draw(tri[0], tri[1], tri[2]);
  const std::vector<int> llvmpipe = gl.count_coverage(batch);
  long wrong = 0;
  for (size_t i = 0; i < llvmpipe.size(); ++i) {
    wrong += llvmpipe[i] != exact.count[i];
    t.covered += exact.count[i] > 0;
  }
  if (wrong && !t.mismatches) {
    std::printf("first mismatch in a batch of %s (%zu triangles): %ld pixels differ\n", what, batch.size(), wrong);
    for (const auto& tri : batch)
      std::printf("  (%.9g, %.9g) (%.9g, %.9g) (%.9g, %.9g)\n", tri[0].x(), tri[0].y(), tri[1].x(), tri[1].y(),
                  tri[2].x(), tri[2].y());
  }
  t.mismatches += wrong;
  t.pixels += long(llvmpipe.size());
  t.triangles += int(batch.size());
  ++t.draws;
}

}  // namespace

int main() {
  std::string why_not;
  auto gl = kit_test::llvmpipe_renderer::open(width, height, margin, why_not);
  if (!gl) {
    std::printf("skipped: %s\n", why_not.c_str());
    return 77;
  }
  std::printf("renderer: %s\n", gl->renderer_name().c_str());
  std::mt19937 rng(2024);
  using kit_test::grid_vertices;
  tally random, meshes;
  // Random triangles, 40 to a draw, reaching a little past the image; a third with every vertex
  // on a pixel centre.
  for (int draw = 0; draw < 150; ++draw) {
    const auto where = draw % 3 == 0 ? grid_vertices::pixel_centres : grid_vertices::grid_256;
    const double size = draw % 2 ? 24.0 : 150.0;  // small ones and ones as large as the image
    std::uniform_real_distribution<double> corner(-16.0, width + 16.0 - size);
    std::vector<kit_test::screen_triangle> batch;
    for (int k = 0; k < 40; ++k) {
      const double x0 = corner(rng), y0 = corner(rng);
      auto tri = kit_test::random_triangle(0, size, where, rng);
      for (auto& p : tri) p += Eigen::Vector2d(std::floor(x0), std::floor(y0));  // whole pixels keep the grid
      batch.push_back(tri);
    }
    compare(*gl, batch, "random triangles", random);
  }
  // Jittered triangulated grids covering the image: every pixel once in both.
  std::uniform_real_distribution<double> cell(2.0, 20.0);
  for (int mesh = 0; mesh < 200; ++mesh) {
    const auto where = mesh % 2 ? grid_vertices::pixel_centres : grid_vertices::grid_256;
    compare(*gl, kit_test::jittered_grid(width, height, cell(rng), where, rng), "a mesh", meshes);
  }
  for (const auto& [name, t] : {std::pair<const char*, const tally&>{"random triangles", random}, {"meshes", meshes}})
    std::printf("%s: %d triangles in %d draws, %ld pixels compared (%ld covered), %ld mismatches\n", name,
                t.triangles, t.draws, t.pixels, t.covered, t.mismatches);
  const long total = random.pixels + meshes.pixels, mismatches = random.mismatches + meshes.mismatches;
  std::printf("llvmpipe against the exact core: %ld pixels compared, %ld mismatches\n", total, mismatches);
  return mismatches == 0 ? 0 : 1;
}
