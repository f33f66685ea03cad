#pragma once

// The input kinds that draw: "scene" (a scene in the scene format through the course's matrices)
// and "screen_triangles" (a rasterization task's exact input). Shared by the A1 and A2 drivers.
//
// A filled scene runs the rasterizer's vertex stage here (model, view, projection, near-plane
// clipping, divide, viewport: the same arithmetic as rst::rasterizer::draw) and hands the
// screen-space triangles to draw_screen_triangles, so that output.json can list them: the trusted
// side classifies pixels from the reference's list. "transform_screen" changes the screen-space
// triangles before they are drawn; the grader uses it to run the reference with a classic mistake
// (depth reversed, clockwise triangles dropped, pixel centres off by half a pixel, no depth test).

#include <cmath>
#include <optional>

#include "a1.h"
#include "camera.h"
#include "clip.h"
#include "driver_io.h"
#include "projection_mistakes.h"
#include "scene_loader.h"
#include "scene_test_input.h"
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
    out.push_back(json{{"v", v}, {"color", vector(t.getColor())}, {"w", json::array({t.w[0], t.w[1], t.w[2]})}});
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

// Draws the triangles in order; with "no_depth_test" in `how` (a "transform_screen" object, or a
// "screen_triangles" input), each after the depth buffer is cleared, as a rasterize_triangle that
// writes every covered pixel draws them: the triangle drawn last wins, and the depth buffer holds
// its depth.
inline void draw_in_order(rst::rasterizer& r, const std::vector<Triangle>& triangles, const json& how) {
  if (!how.is_object() || !how.value("no_depth_test", false)) {
    r.draw_screen_triangles(triangles);
    return;
  }
  for (const Triangle& t : triangles) {
    r.clear(rst::Buffers::Depth);
    r.draw_screen_triangles({t});
  }
}

// For "count_writes": which triangles claimed each pixel, measured here, in buffers the student's
// code never sees. The triangles are drawn one call each into the rasterizer of the picture, and
// the driver keeps the colour and depth buffers from before each call: a triangle claims a pixel
// when its call changed that pixel's colour (by more than half a level in a channel) or its depth.
// A rewrite with the colour and depth already there (a resolve that writes every pixel of the
// bounding box with the average of its samples) claims nothing. Per pixel, in get_index order,
// three floats: how many triangles claimed it, the first and the second of them (their index in
// the test's list; -1: none). (A counter inside the rasterizer would be a member that
// rasterize_triangle, a member function, could reset; triangles drawn each into a rasterizer of
// its own would be counted with whatever state the student's code keeps outside the rasterizer.)
// A triangle whose draw throws claims what it changed before; the next ones are not drawn.
inline void draw_claiming(rst::rasterizer& r, const std::vector<Triangle>& triangles, std::vector<float>& claims) {
  const size_t pixels = r.frame_buffer().size();
  claims.assign(pixels * 3, -1.0f);
  for (size_t i = 0; i < pixels; ++i) claims[i * 3] = 0;
  const auto same = [](float a, float b, float tolerance) {
    return std::abs(a - b) <= tolerance || a == b || (std::isnan(a) && std::isnan(b));
  };
  for (size_t k = 0; k < triangles.size(); ++k) {
    const std::vector<Eigen::Vector3f> colour = r.frame_buffer();
    const std::vector<float> depth = r.depth_buffer();
    const auto record = [&] {
      const std::vector<Eigen::Vector3f>& colour_now = r.frame_buffer();
      const std::vector<float>& depth_now = r.depth_buffer();
      for (size_t i = 0; i < pixels; ++i) {
        const bool claimed = !same(colour[i].x(), colour_now[i].x(), 0.5f) ||
                             !same(colour[i].y(), colour_now[i].y(), 0.5f) ||
                             !same(colour[i].z(), colour_now[i].z(), 0.5f) || !same(depth[i], depth_now[i], 0.0f);
        if (!claimed) continue;
        float* c = &claims[i * 3];
        if (c[0] < 2) c[1 + int(c[0])] = float(k);
        c[0] += 1;
      }
    };
    try {
      r.draw_screen_triangles({triangles[k]});
    } catch (...) {
      record();
      throw;
    }
    record();
  }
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
  json output{{"kind", "image"}, {"samples", samples}};
  const bool count_writes = input.value("count_writes", false);
  std::vector<float> claims;
  const json drawn = guarded([&] {
    if (count_writes)
      draw_claiming(r, triangles, claims);
    else
      draw_in_order(r, triangles, input);
    return json();
  });
  if (drawn.contains("threw")) output["threw"] = drawn["threw"];
  write_images(r, out_dir, output);
  if (count_writes) {
    write_floats(out_dir / "writes.f32", claims);
    output["writes"] = true;
  }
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

// A scene (scene_test_input.h): the scene in the scene format, parsed by the framework's loader,
// through the course's matrices as the apps build them from its camera (scene_course_draw.h) with
// the app's rotation get_model_matrix(angle), or get_rotation(rotation_axis, angle); a wireframe
// drawn by rasterizer::draw, or filled triangles through vertex_stage.
inline json draw_scene(const json& input, const std::filesystem::path& out_dir) {
  rst::scene s;
  scene_test::drawing d;
  try {
    s = rst::parse_scene(input.at("scene").dump(), "input.scene");
    d = scene_test::drawing_of(s, input);
  } catch (const rst::scene_error& e) {
    throw input_error(e.what());
  } catch (const scene_test::refused& e) {
    throw input_error("input." + e.field + ": " + e.what());
  }
  const float angle = number(input.at("angle"));
  const std::optional<Eigen::Vector3f> axis =
      input.contains("rotation_axis") ? std::optional<Eigen::Vector3f>(vec<3>(input["rotation_axis"])) : std::nullopt;
  rst::course_tasks tasks;
  tasks.model = [axis](float a) { return axis ? get_rotation(*axis, a) : get_model_matrix(a); };
  tasks.projection = get_projection_matrix;
  // A projection mistake's model (projection_mistakes.h): the reference's matrix, changed.
  if (input.contains("projection_mistake")) {
    const std::string id = input["projection_mistake"];
    if (!is_projection_mistake(id)) throw input_error("no projection mistake \"" + id + "\"");
    tasks.projection = [id](float fov, float aspect, float z_near, float z_far) -> Eigen::Matrix4f {
      return projection_with_mistake(
          id, [](double f, double a, double n, double z) { return get_projection_matrix(float(f), float(a), float(n), float(z)); },
          fov, aspect, z_near, z_far);
    };
  }
  tasks.look_at = [](Eigen::Vector3f eye, Eigen::Vector3f gaze, Eigen::Vector3f up) {
    return get_view_matrix(eye, gaze, up);
  };

  rst::rasterizer r(s.width, s.height);
  if (d.samples > 1) r.set_sample_pattern(pattern_for(d.samples));
  json output{{"kind", "image"}, {"samples", d.samples}};
  const json drawn = guarded([&] {
    if (d.filled) {
      const Eigen::Matrix4f view = rst::course_view_matrix(s, tasks);
      const Eigen::Matrix4f projection = rst::course_projection_matrix(s, tasks);
      std::vector<Triangle> screen;
      for (const rst::object& o : s.objects) {
        const std::vector<Triangle> drawn_here =
            vertex_stage(o.mesh.positions, o.mesh.indices, rst::course_vertex_colors(o),
                         rst::course_model_matrix(o, tasks, angle), view, projection, s.width, s.height);
        screen.insert(screen.end(), drawn_here.begin(), drawn_here.end());
      }
      if (input.contains("transform_screen")) screen = transform_screen(screen, input["transform_screen"]);
      output["screen_triangles"] = triangles_json(screen);
      draw_in_order(r, screen, input.value("transform_screen", json::object()));
    } else {
      rst::scene_course_draw(r, s, tasks).draw(angle, rst::Primitive::Line);
    }
    return json();
  });
  if (drawn.contains("threw")) output["threw"] = drawn["threw"];
  write_images(r, out_dir, output);
  return output;
}

}  // namespace driver
