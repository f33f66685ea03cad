#include "app.h"

#include <fmt/format.h>

#include <cstdio>
#include <exception>

#include "image_io.h"
#include "window.h"

namespace rst {

void add_app_options(CLI::App& cli, app_options& options) {
  cli.add_option("-r,--rotation", options.angle, "Render once, rotated by this angle in degrees, and write the image")
      ->each([&options](const std::string&) { options.angle_given = true; });
  cli.add_option("output", options.output, "Write the image to this PNG file instead of opening a window");
  cli.add_flag("--headless", options.headless, "Never open a window (also: RST_HEADLESS=1)");
  cli.add_option("--scene", options.scene_file, "Draw this scene file (docs/students/scenes.md) instead of the course's scene");
}

int run_app(const std::string& name, const app_options& options, const std::function<cv::Mat(float angle)>& render) {
  try {
    std::string output = options.output;
    if (output.empty() && options.angle_given) output = "output.png";
    if (output.empty() && (options.headless || !display_available())) {
      output = name + ".png";
      std::printf("no display: writing %s instead of opening a window\n", output.c_str());
    }
    if (output.empty()) {
      run_window(name, options.angle, render);
      return 0;
    }
    write_png(output, render(options.angle));
    std::printf("wrote %s\n", output.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
    return 1;
  }
}

void explain_empty_frame(const rasterizer& r) {
  static bool explained = false;
  const draw_counters& c = r.counters();
  if (explained || c.triangles_in == 0 || c.triangles_clipped_away < c.triangles_in) return;
  explained = true;
  std::fprintf(stderr,
               "note: all %zu triangles were clipped away: they are behind the camera (or behind its near plane). "
               "Check get_projection_matrix (A1T2): its last row must be (0 0 1 0), so that w = z and points in "
               "front of the camera have w < 0; the untouched stub returns the identity, whose w = 1 puts everything "
               "behind the camera (docs/students/conventions.md).\n",
               c.triangles_in);
}

}  // namespace rst
