// Assignment 1 app: the course's triangle, rotated about z by get_model_matrix (A1T1) and
// projected by get_projection_matrix (A1T2), drawn as a wireframe.
//   a1                    window: a / d rotate by 10 degrees, Esc quits
//   a1 -r 20 [out.png]    writes the triangle rotated by 20 degrees
//   a1 --axis 1 1 0 -r 40 rotates about that axis with get_rotation (A1T3) instead
//   a1 --lookat           views the scene with get_view_matrix(eye, gaze, up) (A1T4)
//   a1 --scene FILE       draws a scene file's triangles as wireframes (docs/students/scenes.md)
#include <CLI/CLI.hpp>
#include <vector>

#include "a1.h"
#include "app.h"
#include "camera.h"
#include "image_io.h"
#include "rasterizer.h"
#include "scene_app.h"

int main(int argc, char** argv) {
  CLI::App cli{"Assignment 1: the model and projection matrices, shown on the course's triangle"};
  rst::app_options options;
  rst::add_app_options(cli, options);
  std::vector<float> axis;
  cli.add_option("--axis", axis, "Rotate about this axis with get_rotation (A1T3) instead of about z")->expected(3);
  bool lookat = false;
  cli.add_flag("--lookat", lookat, "View the scene with get_view_matrix(eye, gaze, up) (A1T4)");
  CLI11_PARSE(cli, argc, argv);

  const auto model = [&](float angle) {
    return axis.empty() ? get_model_matrix(angle) : get_rotation({axis[0], axis[1], axis[2]}, angle);
  };
  if (!options.scene_file.empty()) {
    const auto look_at = [](Eigen::Vector3f eye, Eigen::Vector3f gaze, Eigen::Vector3f up) { return get_view_matrix(eye, gaze, up); };
    const rst::course_tasks tasks{model, get_projection_matrix, look_at, lookat};
    return rst::run_scene_app("a1", options, tasks, [](rst::rasterizer&, const rst::scene&) { return rst::Primitive::Line; });
  }

  const Eigen::Vector3f eye_pos(0, 0, 5);
  const std::vector<Eigen::Vector3f> pos{{2, 0, -2}, {0, 2, -2}, {-2, 0, -2}};
  const std::vector<Eigen::Vector3i> ind{{0, 1, 2}};

  rst::rasterizer r(700, 700);
  const auto pos_id = r.load_positions(pos);
  const auto ind_id = r.load_indices(ind);

  return rst::run_app("a1", options, [&](float angle) {
    r.clear(rst::Buffers::Color | rst::Buffers::Depth);
    r.set_model(model(angle));
    r.set_view(lookat ? get_view_matrix(eye_pos, {0, 0, -1}, {0, 1, 0}) : get_view_matrix(eye_pos));
    r.set_projection(get_projection_matrix(45, 1, 0.1, 50));
    r.draw(pos_id, ind_id, rst::Primitive::Line);
    rst::explain_empty_frame(r);
    return rst::to_image(r.frame_buffer(), 700, 700);
  });
}
