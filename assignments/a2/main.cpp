// Assignment 2 app: the course's two triangles, filled by rasterize_triangle (A2T2) with
// insideTriangle (A2T1) and the z-buffer; --msaa anti-aliases with rasterize_triangle_msaa (A2T3).
//   a2                    window: a / d rotate by 10 degrees, Esc quits
//   a2 out.png            writes the image
//   a2 --msaa out.png     the same with 2 x 2 samples per pixel
//   a2 --scene FILE       draws a scene file (docs/students/scenes.md): always with the z-buffer; its
//                         effects.msaa N > 1 at the standard positions, effects.wireframe as lines
#include <CLI/CLI.hpp>

#include "a1.h"
#include "a2.h"
#include "app.h"
#include "camera.h"
#include "image_io.h"
#include "rasterizer.h"
#include "sample_pattern.h"
#include "scene.h"
#include "scene_app.h"

int main(int argc, char** argv) {
  CLI::App cli{"Assignment 2: filled triangles and the z-buffer, on the course's two triangles"};
  rst::app_options options;
  rst::add_app_options(cli, options);
  bool msaa = false;
  cli.add_flag("--msaa", msaa, "Anti-alias with 2 x 2 samples per pixel (A2T3)");
  CLI11_PARSE(cli, argc, argv);

  if (!options.scene_file.empty()) {
    const auto look_at = [](Eigen::Vector3f eye, Eigen::Vector3f gaze, Eigen::Vector3f up) { return get_view_matrix(eye, gaze, up); };
    const rst::course_tasks tasks{get_model_matrix, get_projection_matrix, look_at};
    return rst::run_scene_app("a2", options, tasks, [](rst::rasterizer& r, const rst::scene& s) {
      if (s.effects.msaa > 1) r.set_sample_pattern(rst::sample_pattern::standard(s.effects.msaa));
      return s.effects.wireframe ? rst::Primitive::Line : rst::Primitive::Triangle;
    });
  }

  using namespace a2_scene;
  rst::rasterizer r(width, height);
  if (msaa) r.set_sample_pattern(rst::sample_pattern::grid(2));
  const auto pos_id = r.load_positions(positions);
  const auto ind_id = r.load_indices(indices);
  const auto col_id = r.load_colors(colors);

  return rst::run_app(msaa ? "a2_msaa" : "a2", options, [&](float angle) {
    r.clear(rst::Buffers::Color | rst::Buffers::Depth);
    r.set_model(get_model_matrix(angle));
    r.set_view(get_view_matrix(eye_pos));
    r.set_projection(get_projection_matrix(45, 1, 0.1, 50));
    r.draw(pos_id, ind_id, col_id, rst::Primitive::Triangle);
    rst::explain_empty_frame(r);
    return rst::to_image(r.frame_buffer(), width, height);
  });
}
