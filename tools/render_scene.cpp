// render_scene SCENE.json OUT.png [--counters]: renders a scene file (docs/students/scenes.md) with the
// scene pipeline (docs/students/effects.md), printing the scene's warnings and notes on stderr and, with
// --counters, what the frame allocated and did.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <stdexcept>

#include "effects_pipeline.h"
#include "image_io.h"
#include "pipeline_counters_text.h"
#include "scene_loader.h"
#include "scene_warnings.h"

int main(int argc, char** argv) {
  CLI::App cli{"Render a scene file with the pipeline compiled for its effects"};
  std::string scene_file, out_file;
  bool counters = false;
  cli.add_option("scene", scene_file, "Scene file (docs/students/scenes.md)")->required();
  cli.add_option("out", out_file, "PNG to write")->required();
  cli.add_flag("--counters", counters, "Print the frame's counters");
  CLI11_PARSE(cli, argc, argv);
  try {
    const rst::scene s = rst::load_scene(scene_file);
    for (const rst::scene_message& m : rst::check_scene(s)) std::fprintf(stderr, "%s\n", rst::to_string(m).c_str());
    const rst::scene_renderer renderer(s);
    const rst::render_output frame = renderer.render();
    rst::write_png(out_file, rst::to_image(frame.frame_buffer, frame.width, frame.height));
    if (counters) std::printf("%s", rst::counters_text(frame.counters).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_scene: %s\n", e.what());
    return 1;
  }
  return 0;
}
