#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

// A plot of error against time on logarithmic axes, one curve per quality knob, each point
// labelled with its setting (docs/students/accuracy.md). Drawn with OpenCV, written as PNG by the caller.
namespace kit_accuracy {

struct plot_point {
  double time_ms = 0;
  double error = 0;  // values <= 0 are drawn at the bottom of the axis
  std::string label;
};

struct plot_curve {
  std::string name;
  std::vector<plot_point> points;  // joined in this order
};

// An 8-bit BGR image, height pixels high and width pixels wide plus the legend's width.
cv::Mat plot_error_against_time(const std::vector<plot_curve>& curves, const std::string& title,
                                const std::string& error_name, int width = 960, int height = 640);

}  // namespace kit_accuracy
