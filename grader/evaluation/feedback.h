#pragma once

// Pictures of an image comparison: ASCII rasters (yours / expected / difference) for tiny images,
// PNG triples for the report otherwise. In the difference, missing and extra pixels have their own
// character and colour (legend_ascii / legend_png).

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "evaluation/evaluation.h"
#include "evaluation/metrics/metric.h"
#include "evaluation/data/outputs.h"

namespace grader {

constexpr int kAsciiMaxWidth = 48, kAsciiMaxHeight = 32;
inline bool ascii_sized(int width, int height) { return width <= kAsciiMaxWidth && height <= kAsciiMaxHeight; }

// One character per pixel, the top row first. palette: the colours of the triangles ('#' when
// there is one, 'A', 'B', ... for several); '*' is any other colour (a blend), '.' black.
std::string ascii_triple(const image_data& yours, const image_data& expected, const pixel_report& report,
                         const std::vector<Eigen::Vector3d>& palette);
extern const char* const legend_ascii;

// Writes <id>_yours.png, <id>_expected.png, <id>_difference.png into dir (small images scaled up
// by whole pixels). Empty, with `error` set, when they cannot be written.
std::optional<image_triple> write_png_triple(const std::filesystem::path& dir, const std::string& id,
                                             const image_data& yours, const image_data& expected,
                                             const pixel_report& report, std::string& error);
extern const char* const legend_png;

}  // namespace grader
