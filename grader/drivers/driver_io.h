#pragma once

// What every driver shares: `<a>_driver <input.json> <out-dir>` reads a test's input (never an
// expected output), runs the task code, and writes raw outputs into out-dir:
//   output.json  {"kind": "call", "function": ..., "results": [{"value": ...} | {"threw": "..."}]}
//                {"kind": "image", "width", "height", "samples", ["threw"], ["screen_triangles"]}
//   color.f32    width * height * 3 little-endian float32, RGB 0..255, row 0 = the top row
//   depth.f32    width * height float32, the depth buffer (+inf where nothing was drawn)
//   writes.f32   width * height * 3 float32, per pixel how many triangles claimed it (changed its
//                colour or depth), the first and the second of them (-1: none), scene_input.h (only
//                for an input with "count_writes": true; output.json then says "writes": true)
// Matrices are arrays of rows. An exception from task code is recorded as "threw" (its what());
// only a fault in the input itself (a grader bug) ends the driver with status 2.

#include <Eigen/Core>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "rasterizer.h"

namespace driver {

using nlohmann::json;

// A fault of the input (not of the task code).
struct input_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline float number(const json& j) {
  if (!j.is_number()) throw input_error("expected a number, got " + j.dump());
  return j.get<float>();
}

inline int integer(const json& j) {
  if (!j.is_number_integer()) throw input_error("expected an integer, got " + j.dump());
  return j.get<int>();
}

template <int N>
Eigen::Matrix<float, N, 1> vec(const json& j) {
  if (!j.is_array() || j.size() != N) throw input_error("expected " + std::to_string(N) + " numbers, got " + j.dump());
  Eigen::Matrix<float, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = number(j[i]);
  return v;
}

inline std::vector<float> numbers(const json& j) {
  if (!j.is_array()) throw input_error("expected a list of numbers, got " + j.dump());
  std::vector<float> v;
  for (const json& x : j) v.push_back(number(x));
  return v;
}

inline std::vector<Eigen::Vector3f> points3(const json& j) {
  if (!j.is_array()) throw input_error("expected a list of [x, y, z], got " + j.dump());
  std::vector<Eigen::Vector3f> v;
  for (const json& x : j) v.push_back(vec<3>(x));
  return v;
}

struct triangle3 {
  Eigen::Vector3f v[3];
};

inline triangle3 triangle(const json& j) {
  if (!j.is_array() || j.size() != 3) throw input_error("expected 3 vertices, got " + j.dump());
  triangle3 t;
  for (int i = 0; i < 3; ++i) t.v[i] = vec<3>(j[i]);
  return t;
}

// A float as JSON (NaN and infinities become null, as nlohmann writes them).
inline json value(float x) { return double(x); }

template <typename Derived>
json matrix(const Eigen::MatrixBase<Derived>& m) {
  json rows = json::array();
  for (int r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(double(m(r, c)));
    rows.push_back(row);
  }
  return rows;
}

template <typename Derived>
json vector(const Eigen::MatrixBase<Derived>& v) {
  json out = json::array();
  for (int i = 0; i < v.size(); ++i) out.push_back(double(v[i]));
  return out;
}

inline json vector(const std::vector<float>& v) {
  json out = json::array();
  for (float x : v) out.push_back(double(x));
  return out;
}

// Runs task code; an exception becomes {"threw": message}, a value {"value": ...}.
inline json guarded(const std::function<json()>& call) {
  try {
    return json{{"value", call()}};
  } catch (const input_error&) {
    throw;
  } catch (const std::exception& e) {
    return json{{"threw", std::string(e.what())}};
  } catch (...) {
    return json{{"threw", "an exception that is not a std::exception"}};
  }
}

// For the "call" kind: `call(function, args)` evaluates one call (and throws input_error for a
// function or argument the driver does not know).
inline json run_calls(const json& input, const std::function<json(const std::string&, const json&)>& call) {
  const std::string function = input.at("function").get<std::string>();
  json calls = input.contains("calls") ? input["calls"] : json::array({input.at("args")});
  json results = json::array();
  for (const json& args : calls) results.push_back(guarded([&] { return call(function, args); }));
  return json{{"kind", "call"}, {"function", function}, {"results", results}};
}

inline void write_floats(const std::filesystem::path& file, const std::vector<float>& data) {
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(data.data()), std::streamsize(data.size() * sizeof(float)));
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

// color.f32 and depth.f32 from the rasterizer's buffers (already row 0 = top), and their size.
inline void write_images(const rst::rasterizer& r, const std::filesystem::path& out_dir, json& output) {
  const int w = r.buffer_width(), h = r.buffer_height();
  std::vector<float> color(size_t(w) * h * 3), depth(size_t(w) * h);
  for (size_t i = 0; i < size_t(w) * h; ++i) {
    for (int c = 0; c < 3; ++c) color[i * 3 + c] = r.frame_buffer()[i][c];
    depth[i] = r.depth_buffer()[i];
  }
  write_floats(out_dir / "color.f32", color);
  write_floats(out_dir / "depth.f32", depth);
  output["width"] = w;
  output["height"] = h;
}

// main() of a driver: `handle(input, out_dir)` returns output.json's content.
inline int main(int argc, char** argv, const std::function<json(const json&, const std::filesystem::path&)>& handle) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s <input.json> <out-dir>\n", argc > 0 ? argv[0] : "driver");
    return 2;
  }
  const std::filesystem::path out_dir = argv[2];
  try {
    std::ifstream in(argv[1]);
    if (!in) throw input_error(std::string("cannot read ") + argv[1]);
    const json input = json::parse(in);
    std::filesystem::create_directories(out_dir);
    const json output = handle(input, out_dir);
    std::ofstream out(out_dir / "output.json");
    out << output.dump(1) << "\n";
    if (!out) throw std::runtime_error("cannot write " + (out_dir / "output.json").string());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "driver: %s\n", e.what());
    return 2;
  }
}

}  // namespace driver
