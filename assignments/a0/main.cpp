// Assignment 0 app: prints what each task returns on the handout's examples and writes a PNG of
// the 3x3 box filter (A0T7): a generated test pattern before and after blurring, side by side.
//   a0              prints the results, writes a0.png
//   a0 out.png      writes out.png instead
// The printed numbers are compared with the handout's "Expected output"; `grader selftest a0`
// runs the public tests. Each task is run on its own: one that throws or returns the wrong size is
// reported and the others still print.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "a0.h"
#include "image_io.h"

namespace {

std::string str(const Eigen::Vector2f& v) { return fmt::format("({:.4f}, {:.4f})", v.x(), v.y()); }
std::string str(const Eigen::Vector3f& v) { return fmt::format("({:.4f}, {:.4f}, {:.4f})", v.x(), v.y(), v.z()); }
std::string str(const std::vector<float>& v) {
  std::string s;
  for (float x : v) s += fmt::format("{}{:g}", s.empty() ? "" : " ", x);
  return s;
}

// The 2D point of a homogeneous one (w = 1 for the matrices of this assignment).
Eigen::Vector2f apply(const Eigen::Matrix3f& m, const Eigen::Vector2f& p) {
  return (m * Eigen::Vector3f(p.x(), p.y(), 1)).head<2>();
}

void run_task(const char* heading, const std::function<void()>& body) {
  std::printf("%s\n", heading);
  try {
    body();
  } catch (const std::exception& e) {
    std::printf("  threw: %s\n", e.what());
  }
  std::printf("\n");
}

// The A0T7 test pattern, width x height, values 0 (black) .. 1 (white): an 8-pixel checkerboard, a
// 1-pixel checkerboard, a single white pixel, a 1-pixel line and the text "A0".
constexpr int kWidth = 80, kHeight = 48, kDotX = 8, kDotY = 25;

std::vector<float> test_pattern() {
  cv::Mat_<float> img(kHeight, kWidth, 0.0f);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < kWidth; ++x) img(y, x) = x < 40 ? float((x / 8 + y / 8) % 2) : float((x + y) % 2);
  img(kDotY, kDotX) = 1.0f;                              // a single white pixel
  cv::line(img, {4, 36}, {16, 44}, 1.0, 1, cv::LINE_8);  // a thin line
  cv::putText(img, "A0", {30, 42}, cv::FONT_HERSHEY_PLAIN, 1.6, 1.0, 1, cv::LINE_8);
  return std::vector<float>(img.begin(), img.end());
}

// Input and output side by side, each pixel drawn as a 6x6 block, labelled, on white.
cv::Mat side_by_side(const std::vector<float>& in, const std::vector<float>& out) {
  constexpr int kZoom = 6, kMargin = 16, kLabel = 28;
  const int pw = kWidth * kZoom, ph = kHeight * kZoom;
  cv::Mat canvas(kLabel + ph + 2 * kMargin, 3 * kMargin + 2 * pw, CV_8UC1, cv::Scalar(255));
  const std::vector<float>* panels[2] = {&in, &out};
  const char* labels[2] = {"input (80 x 48 pixels)", "box_filter_3x3 (A0T7)"};
  for (int i = 0; i < 2; ++i) {
    cv::Mat_<float> f(kHeight, kWidth, const_cast<float*>(panels[i]->data()));
    cv::Mat small, big;
    f.convertTo(small, CV_8U, 255.0);  // rounds and clamps to 0..255
    cv::resize(small, big, {pw, ph}, 0, 0, cv::INTER_NEAREST);
    const int x0 = kMargin + i * (pw + kMargin), y0 = kMargin + kLabel;
    big.copyTo(canvas(cv::Rect(x0, y0, pw, ph)));
    cv::rectangle(canvas, {x0 - 1, y0 - 1}, {x0 + pw, y0 + ph}, cv::Scalar(128));
    cv::putText(canvas, labels[i], {x0, y0 - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0), 1, cv::LINE_AA);
  }
  return canvas;
}

// One function per task: it prints what the task returns on the handout's examples.

void print_rotate_then_translate() {
  const Eigen::Vector3f q = rotate_then_translate({2, 1, 1}, 45, 1, 2);
  std::printf("  P' = %s   (homogeneous %s)\n", str(Eigen::Vector2f(q.head<2>())).c_str(), str(q).c_str());
}

void print_vectors() {
  const Eigen::Vector3f a(1, 2, 3), b(4, 5, 6);
  std::printf("  dot_product(a, b)   = %.4f\n", dot_product(a, b));
  const float theta = angle_between(a, b);
  std::printf("  angle_between(a, b) = %.4f rad = %.2f degrees\n", theta, theta * 180 / M_PI);
  std::printf("  project_onto(b, a)  = %s\n", str(project_onto(b, a)).c_str());
  std::printf("  cross_product(a, b) = %s\n", str(cross_product(a, b)).c_str());
}

void print_point_in_triangle() {
  const Eigen::Vector2f a(0, 0), b(4, 0), c(0, 4);
  for (const Eigen::Vector2f& p : {Eigen::Vector2f(1, 1), Eigen::Vector2f(3, 3), Eigen::Vector2f(2, 0)}) {
    const char* ccw = point_in_triangle(p, a, b, c) ? "inside" : "outside";
    const char* cw = point_in_triangle(p, a, c, b) ? "inside" : "outside";
    std::printf("  (%g, %g)  %-8s (clockwise order a, c, b: %s)\n", p.x(), p.y(), ccw, cw);
  }
}

void print_linear_maps() {
  const Eigen::Vector2f p(2, 1);
  std::printf("  scale_2d(2, 3)            P -> %s\n", str(apply(scale_2d(2, 3), p)).c_str());
  std::printf("  reflect_about_x_axis_2d() P -> %s\n", str(apply(reflect_about_x_axis_2d(), p)).c_str());
  std::printf("  reflect_about_y_axis_2d() P -> %s\n", str(apply(reflect_about_y_axis_2d(), p)).c_str());
  std::printf("  shear_x_2d(1)             P -> %s\n", str(apply(shear_x_2d(1), p)).c_str());
  std::printf("  rotate_2d(90)             P -> %s\n", str(apply(rotate_2d(90), p)).c_str());
}

void print_translation_and_rotation() {
  const Eigen::Vector2f p(2, 1), q(1, 0);
  std::printf("  translate_2d(1, 2)                  P = (2, 1) -> %s\n", str(apply(translate_2d(1, 2), p)).c_str());
  std::printf("  rotate_about_2d((1, 1), 90)         P = (2, 1) -> %s\n",
              str(apply(rotate_about_2d({1, 1}, 90), p)).c_str());
  std::printf("  rotate_2d(90) * translate_2d(1, 0)  Q = (1, 0) -> %s   (translate first, then rotate)\n",
              str(apply(rotate_2d(90) * translate_2d(1, 0), q)).c_str());
  std::printf("  translate_2d(1, 0) * rotate_2d(90)  Q = (1, 0) -> %s   (rotate first, then translate)\n",
              str(apply(translate_2d(1, 0) * rotate_2d(90), q)).c_str());
}

void print_convolve_1d() {
  const std::vector<float> signal{1, 3, 5, 3, 7, 1, 3, 8, 6, 4};
  const std::vector<float> out = convolve_1d(signal, {0.25f, 0.5f, 0.25f});
  std::printf("  signal: %s\n", str(signal).c_str());
  std::printf("  output: %s\n", str(out).c_str());
  if (out.size() != signal.size())
    std::printf("  wrong length: %zu samples out for %zu in\n", out.size(), signal.size());
  else
    std::printf("  output[1] = %g (1/4 * 1 + 1/2 * 3 + 1/4 * 5 = 3)\n", out[1]);
}

// Prints the blurred white pixel and checkerboard, and writes the picture to `output`. Returns
// the app's exit status: 1 when the picture could not be written.
int print_and_draw_box_filter(const std::string& output) {
  const std::vector<float> in = test_pattern();
  std::vector<float> out = box_filter_3x3(in, kWidth, kHeight);
  if (out.size() != in.size()) {
    std::printf("  wrong size: %zu pixels out for %zu in; drawing black instead\n", out.size(), in.size());
    out.assign(in.size(), 0.0f);
  }
  std::printf("  the single white pixel at (x, y) = (%d, %d) and its 8 neighbours become:\n", kDotX, kDotY);
  for (int y = kDotY - 1; y <= kDotY + 1; ++y) {
    std::printf("   ");
    for (int x = kDotX - 1; x <= kDotX + 1; ++x) std::printf(" %.4f", out[y * kWidth + x]);
    std::printf("\n");
  }
  std::printf("  the 1-pixel checkerboard at (60, 8) and (61, 8): %.4f %.4f (4/9 and 5/9 make it flat grey)\n",
              out[8 * kWidth + 60], out[8 * kWidth + 61]);
  try {
    rst::write_png(output, side_by_side(in, out));
    std::printf("  wrote %s (left: input, right: blurred)\n", output.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "a0: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"Assignment 0: the Eigen warm-up. Prints each task's result and writes the box filter's picture"};
  std::string output = "a0.png";
  cli.add_option("output", output, "Where to write the PNG of the box filter (A0T7)")->capture_default_str();
  CLI11_PARSE(cli, argc, argv);

  run_task("A0T1 rotate_then_translate: P = (2, 1), rotated 45 degrees about the origin, then moved by (1, 2)",
           print_rotate_then_translate);
  run_task("A0T2 vectors: a = (1, 2, 3), b = (4, 5, 6)", print_vectors);
  run_task("A0T3 point_in_triangle: triangle (0, 0), (4, 0), (0, 4)", print_point_in_triangle);
  run_task("A0T4 linear maps applied to P = (2, 1)", print_linear_maps);
  run_task("A0T5 translation, rotation about a point, and why the order matters", print_translation_and_rotation);
  run_task("A0T6 convolve_1d with the filter (1/4, 1/2, 1/4), clamp-to-edge", print_convolve_1d);
  int status = 0;
  run_task("A0T7 box_filter_3x3 on an 80 x 48 test pattern, clamp-to-edge",
           [&] { status = print_and_draw_box_filter(output); });
  return status;
}
