#pragma once

// A driver's raw outputs (grader/drivers/driver_io.h), read defensively: whatever a student's
// code left in its output folder is either a well-formed output of the expected shape or an error
// message that says what is wrong with it. Never throws. The expected outputs shipped with the
// student kit are read the same way, their float buffers possibly gzip-compressed.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "evaluation/data/geometry.h"
#include "evaluation/data/test_spec.h"

namespace grader {

struct image_data {
  int width = 0, height = 0;
  std::vector<float> color;   // width * height * 3, RGB 0..255, row 0 = top
  std::vector<float> depth;   // width * height (+inf where nothing was drawn)
  // When the input has "count_writes": width * height * 3, per pixel how many triangles claimed it
  // (changed its colour or depth when drawn), the first and the second of them (their index in the
  // test's list, -1: none); grader/drivers/scene_input.h.
  std::vector<float> writes;
  // Pixels whose colour was NaN or infinite: read as -1000 (so that they count as wrong), and the
  // first of them, for the message.
  int non_finite = 0;
  int first_non_finite_x = -1, first_non_finite_y = -1;

  // Pixel (x, y) with +y up, as in the kit (row 0 of the data is y = height - 1).
  size_t index(int x, int y) const { return size_t(height - 1 - y) * width + x; }
  const float* rgb(int x, int y) const { return &color[index(x, y) * 3]; }
};

struct driver_output {
  nlohmann::json doc;                             // output.json
  std::optional<std::string> threw;               // an image test whose task code threw
  std::optional<image_data> image;                // image tests
  std::vector<screen_triangle> screen_triangles;  // a filled scene: what was rasterized
};

struct read_result {
  std::optional<driver_output> output;
  std::string error;  // when output is empty: what is wrong, for a student to read
};

// Which files hold the outputs: a driver's run writes raw files only (whatever else student code
// leaves in its folder is not read); the expected outputs shipped with the student kit may hold a
// float buffer gzip-compressed instead, "color.f32.gz" in place of "color.f32" (gzip_file.h).
enum class output_files { raw, raw_or_gzip };

// The outputs in `dir` for `test` (its input says how many results or what image size to expect).
read_result read_output(const std::filesystem::path& dir, const test_spec& test, output_files files);

// The number of calls a "call" test makes.
size_t call_count(const nlohmann::json& input);

}  // namespace grader
