#include "evaluation/data/outputs.h"

#include <cmath>
#include <cstring>
#include <fstream>

#include "evaluation/data/gzip_file.h"

namespace grader {

namespace {

using nlohmann::json;

constexpr std::uintmax_t kMaxJsonBytes = 64u << 20;

std::string size_error(const std::string& name, std::uintmax_t size, size_t count) {
  return "the output file " + name + " has " + std::to_string(size) + " bytes; expected " +
         std::to_string(count * sizeof(float)) + " (" + std::to_string(count) + " float32 values)";
}

// The expected outputs' compressed buffer, inflated to at most the bytes expected.
bool read_gzip_floats(const std::filesystem::path& file, size_t count, std::vector<float>& out, std::string& error) {
  const gzip_content content = read_gzip_file(file, count * sizeof(float));
  if (!content.bytes) {
    error = "the output file " + content.error;
    return false;
  }
  if (content.bytes->size() != count * sizeof(float)) {
    error = size_error(file.string() + " (inflated)", content.bytes->size(), count);
    return false;
  }
  out.resize(count);
  std::memcpy(out.data(), content.bytes->data(), content.bytes->size());
  return true;
}

bool read_floats(const std::filesystem::path& file, size_t count, output_files files, std::vector<float>& out,
                 std::string& error) {
  std::error_code ec;
  if (files == output_files::raw_or_gzip && !std::filesystem::exists(file, ec) &&
      std::filesystem::exists(gzip_name(file), ec))
    return read_gzip_floats(gzip_name(file), count, out, error);
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) {
    error = "the output file " + file.filename().string() + " is missing";
    return false;
  }
  if (size != count * sizeof(float)) {
    error = size_error(file.filename().string(), size, count);
    return false;
  }
  out.resize(count);
  std::ifstream in(file, std::ios::binary);
  in.read(reinterpret_cast<char*>(out.data()), std::streamsize(size));
  if (!in) {
    error = "the output file " + file.filename().string() + " cannot be read";
    return false;
  }
  return true;
}

// output.json, parsed: a JSON object of at most kMaxJsonBytes.
bool read_output_json(const std::filesystem::path& file, json& doc, std::string& error) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    error = "the program wrote no output.json (did it crash or exit before the end?)";
    return false;
  }
  if (std::filesystem::file_size(file, ec) > kMaxJsonBytes) {
    error = "output.json is larger than 64 MB";
    return false;
  }
  std::ifstream in(file);
  try {
    doc = json::parse(in);
  } catch (const json::exception& e) {
    error = std::string("output.json is not valid JSON (") + e.what() + ")";
    return false;
  }
  if (!doc.is_object()) {
    error = "output.json is not a JSON object";
    return false;
  }
  return true;
}

// A "call" test's output.json: one result per call, each a value or the message it threw.
bool check_call_results(const json& doc, const json& input, std::string& error) {
  const json* results = doc.contains("results") ? &doc["results"] : nullptr;
  const size_t n = call_count(input);
  if (!results || !results->is_array() || results->size() != n) {
    error = "output.json does not hold the " + std::to_string(n) + " results of the test's calls";
    return false;
  }
  for (size_t i = 0; i < n; ++i) {
    const json& x = (*results)[i];
    if (!x.is_object() || (x.contains("value") == x.contains("threw")) ||
        (x.contains("threw") && !x["threw"].is_string())) {
      error = "output.json: result " + std::to_string(i) + " is neither {\"value\": ...} nor {\"threw\": \"...\"}";
      return false;
    }
  }
  return true;
}

// Pixels whose colour is NaN or infinite are counted and set to -1000, so that they count as
// wrong. (A NaN depth counts as a wrong depth where depths are compared.)
void mark_non_finite(image_data& img) {
  const size_t pixels = size_t(img.width) * size_t(img.height);
  for (size_t p = 0; p < pixels; ++p) {
    float* c = &img.color[p * 3];
    if (std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2])) continue;
    if (img.non_finite++ == 0) {
      img.first_non_finite_x = int(p % img.width);
      img.first_non_finite_y = int(img.height - 1 - long(p / img.width));
    }
    c[0] = c[1] = c[2] = -1000.0f;
  }
}

// An image test's outputs beside output.json (already in out.doc): the message it threw, the
// float buffers of the test's image size, and the screen triangles of a filled scene.
bool read_image_output(const std::filesystem::path& dir, const test_spec& test, output_files files, driver_output& out,
                       std::string& error) {
  const int width = image_width(test), height = image_height(test);
  if (out.doc.contains("threw")) {
    if (!out.doc["threw"].is_string()) {
      error = "output.json: \"threw\" is not a message";
      return false;
    }
    out.threw = out.doc["threw"].get<std::string>().substr(0, 500);
  }
  if (!out.doc.contains("width") || !out.doc.contains("height") || out.doc["width"] != width ||
      out.doc["height"] != height) {
    error = "output.json does not give the image size " + std::to_string(width) + " x " + std::to_string(height);
    return false;
  }
  image_data img;
  img.width = width;
  img.height = height;
  const size_t pixels = size_t(width) * size_t(height);
  if (!read_floats(dir / "color.f32", pixels * 3, files, img.color, error)) return false;
  if (!read_floats(dir / "depth.f32", pixels, files, img.depth, error)) return false;
  if (test.input.value("count_writes", false) && !read_floats(dir / "writes.f32", pixels * 3, files, img.writes, error))
    return false;
  mark_non_finite(img);
  out.image = std::move(img);
  if (out.doc.contains("screen_triangles")) {
    std::string triangles_error;
    if (!parse_triangles(out.doc["screen_triangles"], out.screen_triangles, triangles_error)) {
      error = "output.json: screen_triangles: " + triangles_error;
      return false;
    }
  }
  return true;
}

}  // namespace

size_t call_count(const json& input) {
  if (input.contains("calls") && input["calls"].is_array()) return input["calls"].size();
  return 1;
}

read_result read_output(const std::filesystem::path& dir, const test_spec& test, output_files files) {
  read_result r;
  try {
    driver_output out;
    if (!read_output_json(dir / "output.json", out.doc, r.error)) return r;
    const std::string kind = test.input.value("kind", "");
    bool usable = true;  // a build test: output.json is all there is
    if (kind == "call")
      usable = check_call_results(out.doc, test.input, r.error);
    else if (kind != "build")  // an image
      usable = read_image_output(dir, test, files, out, r.error);
    if (usable) r.output = std::move(out);
    return r;
  } catch (const std::exception& e) {
    r.error = std::string("the outputs cannot be read: ") + e.what();
    return r;
  }
}

}  // namespace grader
