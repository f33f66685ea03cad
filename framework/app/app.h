#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <opencv2/core.hpp>
#include <string>

#include "rasterizer.h"

namespace rst {

// The command line every assignment app shares, as in the course:
//   app                  a window with a/d to rotate and Esc to quit; with no display, writes
//                        <app>.png instead and says so
//   app -r 20 [out.png]  renders once, rotated by 20 degrees, into out.png (default output.png)
//   app out.png          renders once into out.png
//   app --scene FILE     draws that scene file (docs/students/scenes.md) instead of the course's scene
struct app_options {
  float angle = 0.0f;
  bool angle_given = false;
  std::string output;
  bool headless = false;
  std::string scene_file;  // empty: the app's own scene
};

void add_app_options(CLI::App& cli, app_options& options);

// Renders as the options say; render(angle) returns the image for that angle. Returns the
// process exit status (errors are printed, naming what failed).
int run_app(const std::string& name, const app_options& options, const std::function<cv::Mat(float angle)>& render);

// Once per process: when every triangle of the last frame was clipped away, says so on stderr and
// names the usual cause (a projection that puts everything behind the camera).
void explain_empty_frame(const rasterizer& r);

}  // namespace rst
