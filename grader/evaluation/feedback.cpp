#include "evaluation/feedback.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "evaluation/data/png_file.h"

namespace grader {

const char* const legend_ascii =
    "  ('#' or a letter = a triangle's colour, '*' = another colour, '.' = black; in the difference\n"
    "   'x' = missing, '+' = extra, '!' = wrong colour, 'd' = wrong depth, '?' = not counted)\n";
const char* const legend_png =
    "difference: magenta = missing, cyan = extra, yellow = wrong colour, orange = wrong depth, grey = not counted, "
    "the rest dimmed";

namespace {

char symbol(const float* c, const std::vector<Eigen::Vector3d>& palette) {
  if (std::max({c[0], c[1], c[2]}) <= 0.5f) return '.';
  for (size_t i = 0; i < palette.size(); ++i)
    if (std::abs(c[0] - palette[i].x()) <= 1 && std::abs(c[1] - palette[i].y()) <= 1 &&
        std::abs(c[2] - palette[i].z()) <= 1)
      return palette.size() == 1 ? '#' : char('A' + std::min<size_t>(i, 25));
  return '*';
}

char difference(pixel_status s) {
  switch (s) {
    case pixel_status::agree:
      return '.';
    case pixel_status::missing:
      return 'x';
    case pixel_status::extra:
      return '+';
    case pixel_status::wrong_colour:
      return '!';
    case pixel_status::wrong_depth:
      return 'd';
    case pixel_status::not_counted:
      return '?';
  }
  return '?';
}

std::vector<Eigen::Vector3f> pixels_of(const image_data& img) {
  std::vector<Eigen::Vector3f> out(size_t(img.width) * img.height);
  for (size_t i = 0; i < out.size(); ++i)
    out[i] = Eigen::Vector3f(img.color[i * 3], img.color[i * 3 + 1], img.color[i * 3 + 2]);
  return out;
}

}  // namespace

std::string ascii_triple(const image_data& yours, const image_data& expected, const pixel_report& report,
                         const std::vector<Eigen::Vector3d>& palette) {
  std::vector<Eigen::Vector3d> distinct;
  for (const Eigen::Vector3d& c : palette)
    if (std::none_of(distinct.begin(), distinct.end(), [&](const Eigen::Vector3d& d) { return (d - c).norm() < 1; }))
      distinct.push_back(c);
  const int w = expected.width, h = expected.height;
  std::vector<std::string> a(h), b(h), d(h);
  for (int y = h - 1; y >= 0; --y)
    for (int x = 0; x < w; ++x) {
      const pixel_status s = report.status[size_t(y) * w + x];
      a[y] += symbol(yours.rgb(x, y), distinct);
      b[y] += s == pixel_status::not_counted ? '?' : symbol(expected.rgb(x, y), distinct);
      d[y] += difference(s);
    }
  std::string digits;
  for (int x = 0; x < w; ++x) digits += char('0' + x % 10);
  auto pad = [&](const std::string& s) { return s + std::string(size_t(std::max(1, w + 3 - int(s.size()))), ' '); };
  std::string out;
  if (w <= 32) {  // side by side
    out = "      " + pad("yours") + pad("expected") + "difference\n";
    for (int y = h - 1; y >= 0; --y) out += fmt::format("  y={:<3}", y) + pad(a[y]) + pad(b[y]) + d[y] + "\n";
    out += "  x =  " + pad(digits) + pad(digits) + digits + "\n";
  } else {  // one above the other
    for (const auto& [title, rows] : {std::pair{"yours", &a}, std::pair{"expected", &b}, std::pair{"difference", &d}}) {
      out += std::string("  ") + title + ":\n";
      for (int y = h - 1; y >= 0; --y) out += fmt::format("  y={:<3}", y) + (*rows)[y] + "\n";
      out += "  x =  " + digits + "\n";
    }
  }
  return out + legend_ascii;
}

std::optional<image_triple> write_png_triple(const std::filesystem::path& dir, const std::string& id,
                                             const image_data& yours, const image_data& expected,
                                             const pixel_report& report, std::string& error) {
  try {
    std::filesystem::create_directories(dir);
    const int w = expected.width, h = expected.height;
    std::vector<Eigen::Vector3f> diff(size_t(w) * h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float* e = expected.rgb(x, y);
        Eigen::Vector3f c(e[0] * 0.3f, e[1] * 0.3f, e[2] * 0.3f);
        switch (report.status[size_t(y) * w + x]) {
          case pixel_status::agree:
            break;
          case pixel_status::missing:
            c = {255, 0, 255};
            break;
          case pixel_status::extra:
            c = {0, 255, 255};
            break;
          case pixel_status::wrong_colour:
            c = {255, 255, 0};
            break;
          case pixel_status::wrong_depth:
            c = {255, 140, 0};
            break;
          case pixel_status::not_counted:
            c = {90, 90, 90};
            break;
        }
        diff[expected.index(x, y)] = c;
      }
    const int scale = std::max(1, 256 / std::max(w, h));
    auto save = [&](const std::vector<Eigen::Vector3f>& px, const std::string& name) {
      // Each pixel a scale x scale block; each channel rounded to the nearest integer in 0..255.
      std::vector<std::uint8_t> rgb(size_t(w) * scale * h * scale * 3);
      for (int y = 0; y < h * scale; ++y)
        for (int x = 0; x < w * scale; ++x)
          for (int c = 0; c < 3; ++c) {
            const long v = std::lrint(px[size_t(y / scale) * w + x / scale][c]);
            rgb[(size_t(y) * w * scale + x) * 3 + c] = std::uint8_t(std::clamp(v, 0L, 255L));
          }
      const std::filesystem::path file = dir / (id + "_" + name + ".png");
      write_png(file, w * scale, h * scale, rgb);
      return file;
    };
    image_triple t;
    t.yours = save(pixels_of(yours), "yours");
    t.expected = save(pixels_of(expected), "expected");
    t.difference = save(diff, "difference");
    return t;
  } catch (const std::exception& e) {
    error = e.what();
    return std::nullopt;
  }
}

}  // namespace grader
