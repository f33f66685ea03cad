#pragma once

// The input kinds that draw: "scene" (world-space triangles through the course's matrices) and
// "screen_triangles" (a rasterization task's exact input). Shared by the A1 and A2 drivers.
//
// A filled scene runs the rasterizer's vertex stage here (model, view, projection, near-plane
// clipping, divide, viewport: the same arithmetic as rst::rasterizer::draw) and hands the
// screen-space triangles to draw_screen_triangles, so that output.json can list them: the trusted
// side classifies pixels from the reference's list. "transform_screen" changes the screen-space
// triangles before they are drawn; the grader uses it to run the reference with a classic mistake
// (depth reversed, clockwise triangles dropped, pixel centres off by half a pixel).

#include <optional>

#include "a1.h"
#include "camera.h"
#include "clip.h"
#include "driver_io.h"
#include "viewport.h"

namespace driver {

inline rst::sample_pattern pattern_for(int samples) {
  if (samples == 1) return rst::sample_pattern::center();
  if (samples == 4) return rst::sample_pattern::grid(2);
  throw input_error("samples must be 1 or 4, got " + std::to_string(samples));
}

inline json triangles_json(const std::vector<Triangle>& triangles) {
  json out = json::array();
  for (const Triangle& t : triangles) {
    json v = json::array();
    for (int k = 0; k < 3; ++k) v.push_back(vector(t.v[k]));
    out.push_back(json{{"v", v}, {"color", vector(t.getColor())}});
  }
  return out;
}

inline double signed_area(const Triangle& t) {
  return (double(t.v[1].x()) - t.v[0].x()) * (double(t.v[2].y()) - t.v[0].y()) -
         (double(t.v[2].x()) - t.v[0].x()) * (double(t.v[1].y()) - t.v[0].y());
}

inline std::vector<Triangle> transform_screen(std::vector<Triangle> triangles, const json& how) {
  const bool reversed = how.value("depth_reversed", false);
  const bool drop_cw = how.value("drop_clockwise", false);
  const Eigen::Vector2f offset = how.contains("offset") ? vec<2>(how["offset"]) : Eigen::Vector2f::Zero();
  std::vector<Triangle> out;
  for (Triangle t : triangles) {
    if (drop_cw && signed_area(t) < 0) continue;
    for (int k = 0; k < 3; ++k) {
      t.v[k].head<2>() += offset;
      if (reversed) t.v[k].z() = 1.0f - t.v[k].z();
    }
    out.push_back(t);
  }
  return out;
}

inline json draw_screen_triangles(const json& input, const std::filesystem::path& out_dir) {
  const int width = integer(input.at("width")), height = integer(input.at("height"));
  const int samples = input.contains("samples") ? integer(input["samples"]) : 1;
  std::vector<Triangle> triangles;
  for (const json& t : input.at("triangles")) {
    const triangle3 v = triangle(t.at("v"));
    const Eigen::Vector3f c = vec<3>(t.at("color"));
    Triangle tri;
    for (int k = 0; k < 3; ++k) {
      tri.setVertex(k, v.v[k]);
      tri.setColor(k, c.x(), c.y(), c.z());
    }
    triangles.push_back(tri);
  }
  rst::rasterizer r(width, height);
  if (samples > 1) r.set_sample_pattern(pattern_for(samples));
  if (input.value("count_writes", false)) r.count_pixel_writes();
  json output{{"kind", "image"}, {"samples", samples}};
  const json drawn = guarded([&] {
    r.draw_screen_triangles(triangles);
    return json();
  });
  if (drawn.contains("threw")) output["threw"] = drawn["threw"];
  write_images(r, out_dir, output);
  return output;
}

// The vertex stage of rst::rasterizer::draw for filled triangles.
inline std::vector<Triangle> vertex_stage(const std::vector<Eigen::Vector3f>& positions,
                                          const std::vector<Eigen::Vector3i>& indices,
                                          const std::vector<Eigen::Vector3f>& colors, const Eigen::Matrix4f& model,
                                          const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection, int width,
                                          int height) {
  const Eigen::Matrix4f model_view = view * model;
  const Eigen::Matrix4f mvp = projection * model_view;
  std::vector<Triangle> out;
  for (const Eigen::Vector3i& tri : indices) {
    std::vector<rst::clip_vertex> polygon(3);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f& p = positions[tri[k]];
      polygon[k].position = mvp * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
      polygon[k].view_pos = (model_view * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f)).head<3>();
      polygon[k].color = colors[tri[k]];
    }
    const std::vector<rst::clip_vertex> visible = rst::clip_polygon(polygon);
    for (size_t i = 1; i + 1 < visible.size(); ++i) {
      const rst::clip_vertex* v[3] = {&visible[0], &visible[i], &visible[i + 1]};
      Triangle t;
      for (int k = 0; k < 3; ++k) {
        t.setVertex(k, rst::viewport(v[k]->position.head<3>() / v[k]->position.w(), width, height));
        t.setW(k, v[k]->position.w());
        const Eigen::Vector3f c = v[k]->color.cwiseMax(0.0f).cwiseMin(255.0f);
        t.setColor(k, c.x(), c.y(), c.z());
        t.setViewPosition(k, v[k]->view_pos);
      }
      out.push_back(t);
    }
  }
  return out;
}

// A scene: get_model_matrix(angle) (or get_rotation(axis, angle)), the framework's view matrix
// for the eye, get_projection_matrix(fov, aspect, near, far); a wireframe (draw with
// Primitive::Line) or filled triangles.
inline json draw_scene(const json& input, const std::filesystem::path& out_dir) {
  const int width = integer(input.at("width")), height = integer(input.at("height"));
  const int samples = input.contains("samples") ? integer(input["samples"]) : 1;
  const bool filled = input.at("primitive").get<std::string>() == "triangle";
  const std::vector<Eigen::Vector3f> positions = points3(input.at("positions"));
  std::vector<Eigen::Vector3i> indices;
  for (const json& t : input.at("indices")) {
    const Eigen::Vector3i i(integer(t.at(0)), integer(t.at(1)), integer(t.at(2)));
    if ((i.array() < 0).any() || (i.array() >= int(positions.size())).any()) throw input_error("index out of range");
    indices.push_back(i);
  }
  const std::vector<Eigen::Vector3f> colors =
      input.contains("colors") ? points3(input["colors"])
                               : std::vector<Eigen::Vector3f>(positions.size(), Eigen::Vector3f(255, 255, 255));
  if (colors.size() != positions.size()) throw input_error("one colour per position");
  const Eigen::Vector3f eye = vec<3>(input.at("eye"));
  const float angle = number(input.at("angle"));
  const std::optional<Eigen::Vector3f> axis =
      input.contains("rotation_axis") ? std::optional<Eigen::Vector3f>(vec<3>(input["rotation_axis"])) : std::nullopt;
  const float fov = number(input.at("fov")), aspect = number(input.at("aspect"));
  const float near = number(input.at("near")), far = number(input.at("far"));

  rst::rasterizer r(width, height);
  if (samples > 1) r.set_sample_pattern(pattern_for(samples));
  json output{{"kind", "image"}, {"samples", samples}};
  const json drawn = guarded([&] {
    const Eigen::Matrix4f model = axis ? get_rotation(*axis, angle) : get_model_matrix(angle);
    const Eigen::Matrix4f projection = get_projection_matrix(fov, aspect, near, far);
    r.set_model(model);
    r.set_view(get_view_matrix(eye));
    r.set_projection(projection);
    if (filled) {
      std::vector<Triangle> screen =
          vertex_stage(positions, indices, colors, model, get_view_matrix(eye), projection, width, height);
      if (input.contains("transform_screen")) screen = transform_screen(screen, input["transform_screen"]);
      output["screen_triangles"] = triangles_json(screen);
      r.draw_screen_triangles(screen);
    } else {
      const auto pos = r.load_positions(positions);
      const auto ind = r.load_indices(indices);
      const auto col = r.load_colors(colors);
      r.draw(pos, ind, col, rst::Primitive::Line);
    }
    return json();
  });
  if (drawn.contains("threw")) output["threw"] = drawn["threw"];
  write_images(r, out_dir, output);
  return output;
}

}  // namespace driver
