#pragma once

#include <Eigen/Dense>
#include <array>
#include <map>
#include <optional>
#include <vector>

#include "clip.h"
#include "sample_pattern.h"
#include "shader.h"
#include "texture.h"
#include "triangle.h"

namespace rst {

enum class Buffers { Color = 1, Depth = 2 };
inline Buffers operator|(Buffers a, Buffers b) { return Buffers(int(a) | int(b)); }
inline Buffers operator&(Buffers a, Buffers b) { return Buffers(int(a) & int(b)); }

// Line: the outline of each triangle (wireframe). Triangle: filled, with the depth test.
enum class Primitive { Line, Triangle };

struct pos_buf_id { int pos_id = 0; };
struct ind_buf_id { int ind_id = 0; };
struct col_buf_id { int col_id = 0; };

// What draw() did since the last clear of the colour buffer.
struct draw_counters {
  size_t triangles_in = 0;            // triangles handed to draw()
  size_t triangles_clipped_away = 0;  // of those, entirely behind the near plane
  size_t triangles_rasterized = 0;    // screen-space triangles after clipping (a clipped one can become 2 or 3)
};

// The course's rasterizer, with its API, and the conventions of docs/students/conventions.md:
//  - screen space: pixel (x, y) covers [x, x+1) x [y, y+1), +y up, its centre is (x+0.5, y+0.5);
//  - frame_buffer()[get_index(x, y)] is pixel (x, y); row 0 of the buffer is the top of the
//    image, so the buffer is stored in the order an image file is written;
//  - colours are RGB in 0..255;
//  - depth in [0, 1] after the viewport, smaller is closer, the depth buffer is cleared to +inf;
//  - triangles are clipped against the near plane in homogeneous coordinates.
class rasterizer {
public:
  rasterizer(int w, int h);

  pos_buf_id load_positions(const std::vector<Eigen::Vector3f>& positions);
  ind_buf_id load_indices(const std::vector<Eigen::Vector3i>& indices);
  col_buf_id load_colors(const std::vector<Eigen::Vector3f>& colors);

  void set_model(const Eigen::Matrix4f& m);
  void set_view(const Eigen::Matrix4f& v);
  void set_projection(const Eigen::Matrix4f& p);

  // Anti-aliasing: a pattern with more than one sample allocates per-sample colour and depth
  // storage (and only then); draw() then calls rasterize_triangle_msaa and resolves the samples
  // into the frame buffer by their average.
  void set_sample_pattern(const sample_pattern& pattern);
  const sample_pattern& pattern() const { return samples; }

  // Writes pixel (point.x, point.y); points outside the image are ignored.
  void set_pixel(const Eigen::Vector3f& point, const Eigen::Vector3f& color);

  void clear(Buffers buff);

  void draw(pos_buf_id pos_buffer, ind_buf_id ind_buffer, col_buf_id col_buffer, Primitive type);
  // The same, every vertex white (the course's A1 wireframe).
  void draw(pos_buf_id pos_buffer, ind_buf_id ind_buffer, Primitive type);

  // Fills triangles given directly in screen space (as after draw()'s vertex stage: clipped,
  // divided, viewport applied) with rasterize_triangle, or rasterize_triangle_msaa and the resolve.
  // For tests and the grader's drivers, which hand a rasterization task its exact input.
  void draw_screen_triangles(const std::vector<Triangle>& triangles);

  // Assignment 3's pipeline (framework/course/shaded_draw.cpp), with the course's API. Each triangle of
  // the list holds model-space positions (v[i]), normals, texture coordinates and colours. draw()
  // runs the vertex shader on each position, transforms positions by model, view and projection,
  // and gives each vertex its view-space position (view * model * p) and view-space normal (by
  // the inverse transpose of view * model); clips against the near plane; and fills each
  // screen-space triangle with rasterize_triangle(t, view_pos) (A3T1), which calls the
  // fragment shader per pixel. The default shaders: vertex_shader and normal_fragment_shader.
  void set_texture(Texture tex) { texture = std::move(tex); }
  void set_vertex_shader(vertex_shader_function vert_shader);
  void set_fragment_shader(fragment_shader_function frag_shader);
  void draw(const std::vector<Triangle*>& TriangleList);
  // Fills shaded triangles given directly in screen space (t.view_pos, t.normal, t.tex_coords,
  // t.color set), as after draw()'s vertex stage: for tests and the grader's drivers.
  void draw_shaded_screen_triangles(const std::vector<Triangle>& triangles);

  std::vector<Eigen::Vector3f>& frame_buffer() { return frame_buf; }
  const std::vector<Eigen::Vector3f>& frame_buffer() const { return frame_buf; }
  const std::vector<float>& depth_buffer() const { return depth_buf; }
  int buffer_width() const { return width; }
  int buffer_height() const { return height; }
  const draw_counters& counters() const { return stats; }
  // Bytes held by the colour, depth and per-sample buffers.
  size_t buffer_bytes() const;

  // Index of pixel (x, y) in frame_buffer() and the depth buffer; throws std::out_of_range
  // naming the pixel when it is outside the image.
  int get_index(int x, int y) const;
  // Index of sample s of pixel (x, y) in the per-sample buffers.
  int get_sample_index(int x, int y, int s) const;

private:
  static void check_screen_triangles(const std::vector<Triangle>& triangles, const char* caller);
  void draw_polygon(const std::vector<clip_vertex>& polygon, Primitive type);
  Triangle to_screen(const clip_vertex& a, const clip_vertex& b, const clip_vertex& c) const;
  Eigen::Vector3f to_screen_position(const Eigen::Vector4f& clip) const;
  void draw_line(Eigen::Vector3f begin, Eigen::Vector3f end, const Eigen::Vector3f& color);
  void rasterize_wireframe(const Triangle& t);
  void resolve();

  // A2T2 (assignments/a2/rasterize_triangle.cpp): fill one screen-space triangle, one sample per
  // pixel at its centre, with the depth test against depth_buf.
  void rasterize_triangle(const Triangle& t);
  // A2T3 (assignments/a2/rasterize_triangle_msaa.cpp): the same at every sample of pattern(),
  // with per-sample depth (sample_depth) and colour (set_sample).
  void rasterize_triangle_msaa(const Triangle& t);

  // A3T1 (assignments/a3/rasterize_triangle.cpp): fill one screen-space triangle, one sample per
  // pixel, with the depth test, interpolating colour, normal, texture coordinates and view
  // position perspective-correctly and colouring each pixel with fragment_shader.
  void rasterize_triangle(const Triangle& t, const std::array<Eigen::Vector3f, 3>& view_pos);

  // Per-sample storage, for rasterize_triangle_msaa.
  float& sample_depth(int x, int y, int s) { return sample_depth_buf[get_sample_index(x, y, s)]; }
  void set_sample(int x, int y, int s, const Eigen::Vector3f& color) {
    sample_color_buf[get_sample_index(x, y, s)] = color;
  }

  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();

  std::map<int, std::vector<Eigen::Vector3f>> pos_buf;
  std::map<int, std::vector<Eigen::Vector3i>> ind_buf;
  std::map<int, std::vector<Eigen::Vector3f>> col_buf;

  std::vector<Eigen::Vector3f> frame_buf;
  std::vector<float> depth_buf;
  sample_pattern samples = sample_pattern::center();
  std::vector<Eigen::Vector3f> sample_color_buf;
  std::vector<float> sample_depth_buf;

  std::optional<Texture> texture;
  vertex_shader_function vertex_shader = ::vertex_shader;
  fragment_shader_function fragment_shader = ::normal_fragment_shader;

  draw_counters stats;
  int width, height;
  int next_id = 0;
  int get_next_id() { return next_id++; }
};

}  // namespace rst
