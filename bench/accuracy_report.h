#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "edge_sampling_error.h"
#include "image_error.h"

// The accuracy report's figures and the files written from them (docs/students/accuracy.md).
namespace kit_accuracy {

struct measured_setting {
  std::string knob, label;
  image_error error;
  double time_ms = 0;  // median processor time per frame
  long coverage_faults = -1;
};

struct measured_scene {
  std::string name;   // the scene file's name without folder and extension
  std::string truth;  // how its ground truth was made
  double truth_ms = 0;
  int width = 0, height = 0;
  std::vector<measured_setting> settings;
  cv::Mat contact_sheet;  // the settings' images and error heatmaps, cropped where the error is largest
};

struct measured_anchor {
  std::string pattern;
  double published_mean, published_worst;
  edge_sampling_error measured;
};

// The table of one scene, as printed.
std::string text_table(const measured_scene& s);

// Every scene's rows: scene, knob, setting, mean, rms, max, fraction_off, time_ms, coverage_faults.
std::string csv(const std::vector<measured_scene>& scenes);

// The generated part of docs/students/accuracy.md: per scene its table, plot and contact sheet (files in
// `folder`, relative to the page), then the anchor.
std::string markdown(const std::vector<measured_scene>& scenes, const std::vector<measured_anchor>& anchor,
                     const std::string& folder, int runs);

// Error against time on log axes, one curve per knob.
cv::Mat error_time_plot(const measured_scene& s);

// Each setting's image beside its error heatmap, cropped to the `crop` x `crop` window where the
// first setting's error is largest, magnified `zoom` times, labelled.
cv::Mat contact_sheet(const std::vector<frame>& images, const std::vector<std::string>& labels, const frame& truth,
                      int width, int height, int crop, int zoom);

}  // namespace kit_accuracy
