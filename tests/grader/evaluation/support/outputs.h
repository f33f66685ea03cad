#pragma once

// Test support: hand-made driver outputs and test specs.

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evaluation/data/geometry.h"
#include "run_driver.h"
#include "evaluation/data/test_spec.h"

namespace grader_test {

// A test spec from JSON, through the real loader.
inline grader::test_spec spec(const nlohmann::json& j, const std::string& assignment) {
  temp_dir dir("spec");
  std::ofstream(dir.path / "t.json") << j.dump();
  return grader::load_test(dir.path / "t.json", assignment);
}

inline void write_json(const fs::path& dir, const nlohmann::json& doc) {
  fs::create_directories(dir);
  std::ofstream(dir / "output.json") << doc.dump();
}

inline void write_calls(const fs::path& dir, const nlohmann::json& results) {
  write_json(dir, {{"kind", "call"}, {"results", results}});
}

inline void write_floats(const fs::path& file, const std::vector<float>& v) {
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(float)));
}

// An image as the drivers write it: rows from the top, +y up for pixel (x, y).
struct image {
  int width, height;
  std::vector<float> color, depth;
  image(int w, int h) : width(w), height(h), color(size_t(w) * h * 3, 0.0f), depth(size_t(w) * h, INFINITY) {}
  size_t index(int x, int y) const { return size_t(height - 1 - y) * width + x; }
  void set(int x, int y, float r, float g, float b, float d = 0.5f) {
    const size_t i = index(x, y);
    color[i * 3] = r;
    color[i * 3 + 1] = g;
    color[i * 3 + 2] = b;
    depth[i] = d;
  }
  const float* at(int x, int y) const { return &color[index(x, y) * 3]; }
  void write(const fs::path& dir, nlohmann::json extra = nlohmann::json::object()) const {
    extra["kind"] = "image";
    extra["width"] = width;
    extra["height"] = height;
    write_json(dir, extra);
    write_floats(dir / "color.f32", color);
    write_floats(dir / "depth.f32", depth);
  }
};

// What the reference draws for screen triangles with one sample per pixel (centre inside by the
// geometry, nearest wins), ignoring exact ties.
inline image draw(const std::vector<grader::screen_triangle>& tris, int w, int h) {
  image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double best = INFINITY;
      for (const auto& t : tris)
        if (t.inside(x + 0.5, y + 0.5) && t.depth_at(x + 0.5, y + 0.5) < best) {
          best = t.depth_at(x + 0.5, y + 0.5);
          img.set(x, y, float(t.color.x()), float(t.color.y()), float(t.color.z()), float(best));
        }
    }
  return img;
}

}  // namespace grader_test
