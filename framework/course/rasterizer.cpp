#include "rasterizer.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "line.h"
#include "viewport.h"

namespace rst {

namespace {

template <typename Map>
const auto& find_buffer(const Map& buffers, int id, const char* what) {
  auto it = buffers.find(id);
  if (it == buffers.end())
    throw std::invalid_argument(fmt::format("rasterizer::draw: no {} buffer has id {}", what, id));
  return it->second;
}

void check_matrix(const Eigen::Matrix4f& m, const char* which) {
  if (!m.allFinite())
    throw std::invalid_argument(fmt::format("rasterizer::set_{}: the matrix has a NaN or infinite entry", which));
}

}  // namespace

rasterizer::rasterizer(int w, int h) : width(w), height(h) {
  if (w <= 0 || h <= 0 || w > 16384 || h > 16384)
    throw std::invalid_argument(fmt::format("rasterizer: image size {}x{} is not in 1..16384", w, h));
  frame_buf.resize(size_t(w) * h);
  depth_buf.resize(size_t(w) * h);
  clear(Buffers::Color | Buffers::Depth);
}

pos_buf_id rasterizer::load_positions(const std::vector<Eigen::Vector3f>& positions) {
  for (size_t i = 0; i < positions.size(); ++i)
    if (!positions[i].allFinite())
      throw std::invalid_argument(fmt::format(
          "rasterizer::load_positions: position {} is ({}, {}, {}); NaN and infinite positions cannot be drawn", i,
          positions[i].x(), positions[i].y(), positions[i].z()));
  const int id = get_next_id();
  pos_buf.emplace(id, positions);
  return {id};
}

ind_buf_id rasterizer::load_indices(const std::vector<Eigen::Vector3i>& indices) {
  for (size_t i = 0; i < indices.size(); ++i)
    if ((indices[i].array() < 0).any())
      throw std::invalid_argument(fmt::format("rasterizer::load_indices: triangle {} has a negative index", i));
  const int id = get_next_id();
  ind_buf.emplace(id, indices);
  return {id};
}

col_buf_id rasterizer::load_colors(const std::vector<Eigen::Vector3f>& colors) {
  for (size_t i = 0; i < colors.size(); ++i)
    if (!(colors[i].array() >= 0.0f).all() || !(colors[i].array() <= 255.0f).all())
      throw std::invalid_argument(fmt::format(
          "rasterizer::load_colors: colour {} is ({}, {}, {}); colours are RGB in 0..255", i, colors[i].x(),
          colors[i].y(), colors[i].z()));
  const int id = get_next_id();
  col_buf.emplace(id, colors);
  return {id};
}

void rasterizer::set_model(const Eigen::Matrix4f& m) {
  check_matrix(m, "model");
  model = m;
}

void rasterizer::set_view(const Eigen::Matrix4f& v) {
  check_matrix(v, "view");
  view = v;
}

void rasterizer::set_projection(const Eigen::Matrix4f& p) {
  check_matrix(p, "projection");
  // The lecture's matrix has a last row (0 0 1 0): w = z_view. OpenGL's has (0 0 -1 0), which
  // this kit's near plane rejects as "behind the camera": say so instead of drawing nothing.
  static bool warned = false;
  if (p(3, 2) < 0 && !warned) {
    std::fprintf(stderr,
                 "warning: the projection matrix has w = %g * z (OpenGL's convention); this kit uses the lecture's "
                 "matrix with n = -zNear, f = -zFar, where w = z (docs/students/conventions.md)\n",
                 p(3, 2));
    warned = true;
  }
  projection = p;
}

void rasterizer::set_sample_pattern(const sample_pattern& pattern) {
  if (pattern.count() < 1) throw std::invalid_argument("rasterizer::set_sample_pattern: the pattern has no sample");
  samples = pattern;
  if (samples.count() > 1) {
    sample_color_buf.assign(frame_buf.size() * samples.count(), Eigen::Vector3f::Zero());
    sample_depth_buf.assign(frame_buf.size() * samples.count(), std::numeric_limits<float>::infinity());
  } else {
    sample_color_buf = {};
    sample_depth_buf = {};
  }
}

void rasterizer::clear(Buffers buff) {
  if ((buff & Buffers::Color) == Buffers::Color) {
    std::fill(frame_buf.begin(), frame_buf.end(), Eigen::Vector3f::Zero());
    stats = {};
    std::fill(sample_color_buf.begin(), sample_color_buf.end(), Eigen::Vector3f::Zero());
  }
  if ((buff & Buffers::Depth) == Buffers::Depth) {
    std::fill(depth_buf.begin(), depth_buf.end(), std::numeric_limits<float>::infinity());
    std::fill(sample_depth_buf.begin(), sample_depth_buf.end(), std::numeric_limits<float>::infinity());
  }
}

size_t rasterizer::buffer_bytes() const {
  return frame_buf.size() * sizeof(frame_buf[0]) + depth_buf.size() * sizeof(depth_buf[0]) +
         sample_color_buf.size() * sizeof(Eigen::Vector3f) + sample_depth_buf.size() * sizeof(float);
}

int rasterizer::get_index(int x, int y) const {
  if (x < 0 || x >= width || y < 0 || y >= height)
    throw std::out_of_range(fmt::format("rasterizer::get_index: pixel ({}, {}) is outside the {}x{} image", x, y,
                                        width, height));
  return (height - 1 - y) * width + x;
}

int rasterizer::get_sample_index(int x, int y, int s) const {
  if (s < 0 || s >= samples.count())
    throw std::out_of_range(fmt::format("rasterizer::get_sample_index: sample {} of a {}-sample pattern", s,
                                        samples.count()));
  if (sample_color_buf.empty())
    throw std::logic_error("rasterizer::get_sample_index: no per-sample buffer; call set_sample_pattern first");
  return get_index(x, y) * samples.count() + s;
}

void rasterizer::set_pixel(const Eigen::Vector3f& point, const Eigen::Vector3f& color) {
  const int x = static_cast<int>(point.x()), y = static_cast<int>(point.y());
  if (!(point.x() >= 0 && point.y() >= 0) || x >= width || y >= height) return;
  frame_buf[get_index(x, y)] = color;
}

void rasterizer::draw(pos_buf_id pos_buffer, ind_buf_id ind_buffer, Primitive type) {
  const auto& positions = find_buffer(pos_buf, pos_buffer.pos_id, "position");
  const int id = get_next_id();
  col_buf.emplace(id, std::vector<Eigen::Vector3f>(positions.size(), Eigen::Vector3f(255, 255, 255)));
  draw(pos_buffer, ind_buffer, col_buf_id{id}, type);
  col_buf.erase(id);
}

void rasterizer::draw(pos_buf_id pos_buffer, ind_buf_id ind_buffer, col_buf_id col_buffer, Primitive type) {
  const auto& positions = find_buffer(pos_buf, pos_buffer.pos_id, "position");
  const auto& indices = find_buffer(ind_buf, ind_buffer.ind_id, "index");
  const auto& colors = find_buffer(col_buf, col_buffer.col_id, "colour");
  const Eigen::Matrix4f model_view = view * model;
  const Eigen::Matrix4f mvp = projection * model_view;

  // The vertex stage first, once per vertex that a triangle uses, so that a bad vertex is reported
  // before any pixel is written: finite positions and matrices can still overflow float (a huge
  // scale, a huge coordinate), and an infinite or NaN clip position cannot be clipped or divided.
  std::vector<Eigen::Vector4f> clip(positions.size());
  std::vector<Eigen::Vector3f> view_pos(positions.size());
  std::vector<char> transformed(positions.size(), 0);
  for (size_t t = 0; t < indices.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int i = indices[t][k];
      if (i >= static_cast<int>(positions.size()) || i >= static_cast<int>(colors.size()))
        throw std::out_of_range(fmt::format(
            "rasterizer::draw: triangle {} uses vertex {}, but {} positions and {} colours are loaded", t, i,
            positions.size(), colors.size()));
      if (transformed[i]) continue;
      transformed[i] = 1;
      const Eigen::Vector4f p = positions[i].homogeneous();
      clip[i] = mvp * p;
      view_pos[i] = (model_view * p).head<3>();
      if (!clip[i].allFinite() || !view_pos[i].allFinite())
        throw std::invalid_argument(fmt::format(
            "rasterizer::draw: triangle {} uses position {} ({}, {}, {}), which becomes ({}, {}, {}, {}) in clip "
            "space: the model, view and projection matrices overflow float; nothing was drawn",
            t, i, positions[i].x(), positions[i].y(), positions[i].z(), clip[i].x(), clip[i].y(), clip[i].z(),
            clip[i].w()));
    }

  for (size_t t = 0; t < indices.size(); ++t) {
    std::vector<clip_vertex> polygon(3);
    for (int k = 0; k < 3; ++k) {
      const int i = indices[t][k];
      polygon[k].position = clip[i];
      polygon[k].view_pos = view_pos[i];
      polygon[k].color = colors[i];
    }
    const std::vector<clip_vertex> visible = clip_polygon(polygon);
    ++stats.triangles_in;
    if (visible.empty()) ++stats.triangles_clipped_away;
    draw_polygon(visible, type);
  }
  if (type == Primitive::Triangle && samples.count() > 1) resolve();
}

void rasterizer::check_screen_triangles(const std::vector<Triangle>& triangles, const char* caller) {
  // Triangle's members are public, so its setters' checks can be bypassed: check again, all
  // triangles before any is drawn.
  for (size_t i = 0; i < triangles.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (!triangles[i].v[k].allFinite() || !std::isfinite(triangles[i].w[k]) || triangles[i].w[k] == 0.0f)
        throw std::invalid_argument(fmt::format(
            "rasterizer::{}: triangle {} vertex {} is ({}, {}, {}) with w = {}; positions must "
            "be finite and w finite and non-zero; nothing was drawn",
            caller, i, k, triangles[i].v[k].x(), triangles[i].v[k].y(), triangles[i].v[k].z(), triangles[i].w[k]));
}

void rasterizer::draw_screen_triangles(const std::vector<Triangle>& triangles) {
  check_screen_triangles(triangles, "draw_screen_triangles");
  for (const Triangle& t : triangles) {
    ++stats.triangles_in;
    ++stats.triangles_rasterized;
    if (samples.count() > 1)
      rasterize_triangle_msaa(t);
    else
      rasterize_triangle(t);
  }
  if (samples.count() > 1) resolve();
}

void rasterizer::draw_polygon(const std::vector<clip_vertex>& polygon, Primitive type) {
  if (polygon.empty()) return;
  if (type == Primitive::Line) {
    for (size_t i = 0; i < polygon.size(); ++i) {
      const clip_vertex& a = polygon[i];
      const clip_vertex& b = polygon[(i + 1) % polygon.size()];
      draw_line(to_screen_position(a.position), to_screen_position(b.position), a.color);
    }
    return;
  }
  for (size_t i = 1; i + 1 < polygon.size(); ++i) {
    ++stats.triangles_rasterized;
    const Triangle t = to_screen(polygon[0], polygon[i], polygon[i + 1]);
    if (samples.count() > 1)
      rasterize_triangle_msaa(t);
    else
      rasterize_triangle(t);
  }
}

Eigen::Vector3f rasterizer::to_screen_position(const Eigen::Vector4f& clip) const {
  return viewport(clip.head<3>() / clip.w(), width, height);
}

Triangle rasterizer::to_screen(const clip_vertex& a, const clip_vertex& b, const clip_vertex& c) const {
  Triangle t;
  const clip_vertex* v[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k) {
    t.setVertex(k, to_screen_position(v[k]->position));
    t.setW(k, v[k]->position.w());
    const Eigen::Vector3f col = v[k]->color.cwiseMax(0.0f).cwiseMin(255.0f);
    t.setColor(k, col.x(), col.y(), col.z());
    t.setNormal(k, v[k]->normal);
    t.setTexCoord(k, v[k]->tex_coords.x(), v[k]->tex_coords.y());
    t.setViewPosition(k, v[k]->view_pos);
  }
  return t;
}

void rasterizer::draw_line(Eigen::Vector3f begin, Eigen::Vector3f end, const Eigen::Vector3f& color) {
  rst::draw_line(begin.head<2>(), end.head<2>(), width, height,
                 [&](int x, int y) { frame_buf[get_index(x, y)] = color; });
}

void rasterizer::rasterize_wireframe(const Triangle& t) {
  draw_line(t.a(), t.b(), t.getColor());
  draw_line(t.b(), t.c(), t.getColor());
  draw_line(t.c(), t.a(), t.getColor());
}

void rasterizer::resolve() {
  const int n = samples.count();
  for (size_t i = 0; i < frame_buf.size(); ++i) {
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    for (int s = 0; s < n; ++s) sum += sample_color_buf[i * n + s];
    frame_buf[i] = sum / float(n);
  }
}

}  // namespace rst
