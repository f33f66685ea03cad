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

}  // namespace

size_t call_count(const json& input) {
  if (input.contains("calls") && input["calls"].is_array()) return input["calls"].size();
  return 1;
}

read_result read_output(const std::filesystem::path& dir, const test_spec& test, output_files files) {
  read_result r;
  try {
    const std::filesystem::path file = dir / "output.json";
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
      r.error = "the program wrote no output.json (did it crash or exit before the end?)";
      return r;
    }
    if (std::filesystem::file_size(file, ec) > kMaxJsonBytes) {
      r.error = "output.json is larger than 64 MB";
      return r;
    }
    std::ifstream in(file);
    driver_output out;
    try {
      out.doc = json::parse(in);
    } catch (const json::exception& e) {
      r.error = std::string("output.json is not valid JSON (") + e.what() + ")";
      return r;
    }
    if (!out.doc.is_object()) {
      r.error = "output.json is not a JSON object";
      return r;
    }
    const std::string kind = test.input.value("kind", "");
    if (kind == "build") {
      r.output = std::move(out);
      return r;
    }
    if (kind == "call") {
      const json* results = out.doc.contains("results") ? &out.doc["results"] : nullptr;
      const size_t n = call_count(test.input);
      if (!results || !results->is_array() || results->size() != n) {
        r.error = "output.json does not hold the " + std::to_string(n) + " results of the test's calls";
        return r;
      }
      for (size_t i = 0; i < n; ++i) {
        const json& x = (*results)[i];
        if (!x.is_object() || (x.contains("value") == x.contains("threw")) ||
            (x.contains("threw") && !x["threw"].is_string())) {
          r.error =
              "output.json: result " + std::to_string(i) + " is neither {\"value\": ...} nor {\"threw\": \"...\"}";
          return r;
        }
      }
      r.output = std::move(out);
      return r;
    }
    // An image.
    const int width = image_width(test), height = image_height(test);
    if (out.doc.contains("threw")) {
      if (!out.doc["threw"].is_string()) {
        r.error = "output.json: \"threw\" is not a message";
        return r;
      }
      out.threw = out.doc["threw"].get<std::string>().substr(0, 500);
    }
    if (!out.doc.contains("width") || !out.doc.contains("height") || out.doc["width"] != width ||
        out.doc["height"] != height) {
      r.error = "output.json does not give the image size " + std::to_string(width) + " x " + std::to_string(height);
      return r;
    }
    image_data img;
    img.width = width;
    img.height = height;
    const size_t pixels = size_t(width) * size_t(height);
    if (!read_floats(dir / "color.f32", pixels * 3, files, img.color, r.error)) return r;
    if (!read_floats(dir / "depth.f32", pixels, files, img.depth, r.error)) return r;
    if (test.input.value("count_writes", false) && !read_floats(dir / "writes.f32", pixels * 3, files, img.writes, r.error))
      return r;
    for (size_t p = 0; p < pixels; ++p) {
      float* c = &img.color[p * 3];
      if (std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2])) continue;
      if (img.non_finite++ == 0) {
        img.first_non_finite_x = int(p % width);
        img.first_non_finite_y = int(height - 1 - long(p / width));
      }
      c[0] = c[1] = c[2] = -1000.0f;
    }
    // A NaN depth counts as a wrong depth where depths are compared.
    out.image = std::move(img);
    if (out.doc.contains("screen_triangles")) {
      std::string error;
      if (!parse_triangles(out.doc["screen_triangles"], out.screen_triangles, error)) {
        r.error = "output.json: screen_triangles: " + error;
        return r;
      }
    }
    r.output = std::move(out);
    return r;
  } catch (const std::exception& e) {
    r.error = std::string("the outputs cannot be read: ") + e.what();
    return r;
  }
}

}  // namespace grader
