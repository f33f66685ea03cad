// Frames per second of the A3 reference in each mode, on the A3 scene at 700 x 700: the time of
// render_frame (clear, matrices, draw: vertex stage, clipping, A3T1 and the shader), without
// converting or writing the image. A command, not a test (docs/instructors/performance.md):
//   a3_frame_rate [--frames N]
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>

#include "modes.h"
#include "scene.h"

int main(int argc, char** argv) {
  CLI::App cli{"Frames per second of the A3 reference per mode, 700 x 700"};
  int frames = 30;
  cli.add_option("--frames", frames, "Frames per mode (after one warm-up frame)")->check(CLI::PositiveNumber);
  CLI11_PARSE(cli, argc, argv);

  using namespace a3_scene;
  std::vector<Triangle> triangles = model_triangles();
  const std::vector<Triangle*> list = rst::triangle_pointers(triangles);
  std::printf("%-13s %8s %10s\n", "mode", "fps", "ms/frame");
  for (const auto& entry : mode_shaders()) {
    rst::rasterizer r(width, height);
    set_mode(r, entry.first);
    render_frame(r, list, 0);  // warm-up
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < frames; ++i) render_frame(r, list, 10.0f * i);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%-13s %8.1f %10.2f\n", entry.first.c_str(), frames / seconds, 1000 * seconds / frames);
  }
  return 0;
}
