// Assignment 3's pipeline (rasterizer.h): vertex shader, view-space attributes, clipping, and
// rasterize_triangle(t, view_pos) (A3T1) with the fragment shader. In its own file so that the
// apps of A0-A2, which never call it, do not need A3T1.
#include <fmt/format.h>

#include <stdexcept>

#include "rasterizer.h"

namespace rst {

void rasterizer::set_vertex_shader(vertex_shader_function vert_shader) {
  if (!vert_shader) throw std::invalid_argument("rasterizer::set_vertex_shader: empty shader");
  vertex_shader = std::move(vert_shader);
}

void rasterizer::set_fragment_shader(fragment_shader_function frag_shader) {
  if (!frag_shader) throw std::invalid_argument("rasterizer::set_fragment_shader: empty shader");
  fragment_shader = std::move(frag_shader);
}

void rasterizer::draw(const std::vector<Triangle*>& TriangleList) {
  const Eigen::Matrix4f model_view = view * model;
  const Eigen::Matrix4f mvp = projection * model_view;
  // Normals are covectors: a non-uniform scale in the model matrix would tilt them if they were
  // transformed like positions; the inverse transpose keeps them perpendicular to the surface.
  const Eigen::Matrix3f normal_matrix = model_view.topLeftCorner<3, 3>().inverse().transpose();
  if (!normal_matrix.allFinite())
    throw std::invalid_argument("rasterizer::draw: the model-view matrix is singular; normals cannot be transformed");

  for (size_t i = 0; i < TriangleList.size(); ++i) {
    const Triangle& in = *TriangleList[i];
    std::vector<clip_vertex> polygon(3);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector4f p = vertex_shader(vertex_shader_payload{in.v[k]}).homogeneous();
      clip_vertex& out = polygon[k];
      out.position = mvp * p;
      out.view_pos = (model_view * p).head<3>();
      out.normal = (normal_matrix * in.normal[k]).normalized();
      out.tex_coords = in.tex_coords[k];
      out.color = in.color[k] * 255.0f;
      if (!out.position.allFinite() || !out.view_pos.allFinite())
        throw std::invalid_argument(fmt::format(
            "rasterizer::draw: triangle {} vertex {} ({}, {}, {}) overflows float in clip space", i, k, in.v[k].x(),
            in.v[k].y(), in.v[k].z()));
    }
    const std::vector<clip_vertex> visible = clip_polygon(polygon);
    ++stats.triangles_in;
    if (visible.empty()) ++stats.triangles_clipped_away;
    for (size_t j = 1; j + 1 < visible.size(); ++j) {
      ++stats.triangles_rasterized;
      const Triangle t = to_screen(visible[0], visible[j], visible[j + 1]);
      rasterize_triangle(t, {t.view_pos[0], t.view_pos[1], t.view_pos[2]});
    }
  }
}

void rasterizer::draw_shaded_screen_triangles(const std::vector<Triangle>& triangles) {
  check_screen_triangles(triangles, "draw_shaded_screen_triangles");
  for (const Triangle& t : triangles) {
    ++stats.triangles_in;
    ++stats.triangles_rasterized;
    rasterize_triangle(t, {t.view_pos[0], t.view_pos[1], t.view_pos[2]});
  }
}

}  // namespace rst
