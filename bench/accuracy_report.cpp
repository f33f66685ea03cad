#include "accuracy_report.h"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "error_time_plot.h"
#include "image_io.h"

namespace kit_accuracy {

namespace {
std::string faults_text(long faults) { return faults < 0 ? "" : std::to_string(faults); }
}  // namespace

std::string text_table(const measured_scene& s) {
  std::string out = fmt::format("{} ({}x{}; ground truth: {}, {:.0f} ms)\n", s.name, s.width, s.height, s.truth, s.truth_ms);
  out += fmt::format("  {:<48} {:<11} {:>8} {:>8} {:>7} {:>9} {:>10} {:>7}\n", "knob", "setting", "mean", "rms", "max",
                     ">1/255", "time ms", "faults");
  for (const measured_setting& m : s.settings)
    out += fmt::format("  {:<48} {:<11} {:>8.5f} {:>8.5f} {:>7.4f} {:>9.5f} {:>10.3f} {:>7}\n", m.knob, m.label,
                       m.error.mean, m.error.rms, m.error.max, m.error.fraction_off, m.time_ms,
                       faults_text(m.coverage_faults));
  return out;
}

std::string csv(const std::vector<measured_scene>& scenes) {
  std::string out = "scene,knob,setting,mean,rms,max,fraction_off,time_ms,coverage_faults\n";
  for (const measured_scene& s : scenes)
    for (const measured_setting& m : s.settings)
      out += fmt::format("{},\"{}\",{},{:.6f},{:.6f},{:.6f},{:.6f},{:.3f},{}\n", s.name, m.knob, m.label, m.error.mean,
                         m.error.rms, m.error.max, m.error.fraction_off, m.time_ms, faults_text(m.coverage_faults));
  return out;
}

std::string markdown(const std::vector<measured_scene>& scenes, const std::vector<measured_anchor>& anchor,
                     const std::string& folder, int runs) {
  std::string out;
  for (const measured_scene& s : scenes) {
    out += fmt::format("### `{}` ({} × {})\n\nGround truth: {} ({:.0f} ms once). Times: median processor time of {} "
                       "frames.\n\n",
                       s.name, s.width, s.height, s.truth, s.truth_ms, runs);
    out += "| knob | setting | mean | RMS | max | > 1/255 | ms per frame | coverage faults |\n";
    out += "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const measured_setting& m : s.settings)
      out += fmt::format("| {} | {} | {:.5f} | {:.5f} | {:.4f} | {:.5f} | {:.3f} | {} |\n", m.knob, m.label,
                         m.error.mean, m.error.rms, m.error.max, m.error.fraction_off, m.time_ms,
                         faults_text(m.coverage_faults));
    out += fmt::format("\n![mean error against time, {0}]({1}/{0}_plot.png)\n\n", s.name, folder);
    out += fmt::format("![images and error heatmaps, {0}]({1}/{0}_images.png)\n\n", s.name, folder);
  }
  out += "### Sanity anchor: straight edges through one pixel\n\n";
  out += "| pattern | mean error | published | worst case | published |\n| --- | --- | --- | --- | --- |\n";
  for (const measured_anchor& a : anchor)
    out += fmt::format("| {} | {:.4f} | {:.3f} | {:.4f} | {:.3f} |\n", a.pattern, a.measured.mean_abs, a.published_mean,
                       a.measured.worst, a.published_worst);
  return out;
}

cv::Mat error_time_plot(const measured_scene& s) {
  std::vector<plot_curve> curves;
  for (const measured_setting& m : s.settings) {
    if (curves.empty() || curves.back().name != m.knob) curves.push_back({m.knob, {}});
    curves.back().points.push_back({m.time_ms, m.error.mean, m.error.mean > 0 ? m.label : m.label + " (0)"});
  }
  return plot_error_against_time(curves, s.name + ": mean error against time per frame", "mean error");
}

cv::Mat contact_sheet(const std::vector<frame>& images, const std::vector<std::string>& labels, const frame& truth,
                      int width, int height, int crop, int zoom) {
  crop = std::min({crop, width, height});
  // The window with the largest error of the first image, on a stride of a quarter window.
  const cv::Mat first = error_heatmap(images.front(), truth, width, height, 1.0);
  cv::Mat grey;
  cv::cvtColor(first, grey, cv::COLOR_BGR2GRAY);
  cv::Mat sums;
  cv::integral(grey, sums, CV_64F);
  cv::Rect best(0, 0, crop, crop);
  double best_sum = -1;
  const int stride = std::max(1, crop / 4);
  for (int y = 0; y + crop <= height; y += stride)
    for (int x = 0; x + crop <= width; x += stride) {
      const double sum = sums.at<double>(y + crop, x + crop) - sums.at<double>(y, x + crop) -
                         sums.at<double>(y + crop, x) + sums.at<double>(y, x);
      if (sum > best_sum) best_sum = sum, best = {x, y, crop, crop};
    }
  const int cell = crop * zoom, label_height = 22, columns = 6;
  const int rows = (int(images.size()) + columns - 1) / columns;
  cv::Mat sheet(rows * (2 * cell + label_height + 8), columns * (cell + 8), CV_8UC3, cv::Scalar(255, 255, 255));
  for (size_t i = 0; i < images.size(); ++i) {
    const int x = int(i % columns) * (cell + 8), y = int(i / columns) * (2 * cell + label_height + 8);
    cv::Mat picture, heat;
    cv::resize(rst::to_image(images[i], width, height)(best), picture, {cell, cell}, 0, 0, cv::INTER_NEAREST);
    cv::resize(error_heatmap(images[i], truth, width, height, 0.5)(best), heat, {cell, cell}, 0, 0, cv::INTER_NEAREST);
    cv::putText(sheet, labels[i], {x + 2, y + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {40, 40, 40}, 1, cv::LINE_AA);
    picture.copyTo(sheet(cv::Rect(x, y + label_height, cell, cell)));
    heat.copyTo(sheet(cv::Rect(x, y + label_height + cell, cell, cell)));
  }
  return sheet;
}

}  // namespace kit_accuracy
