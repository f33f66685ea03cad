#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "blinn_phong.h"
#include "clip.h"
#include "effect_set.h"
#include "exact_raster.h"
#include "line.h"
#include "mipmap.h"
#include "perspective_interpolation.h"
#include "pipeline_counters.h"
#include "texture_sampling.h"
#include "viewport.h"

// The stages of the scene pipeline (effects_pipeline.cpp), each templated on what it reads of
// the effect set so that an effect that is off is no code at all.
namespace rst::pipeline {

// One object as a frame draws it.
struct object_context {
  const rst::object* object = nullptr;
  const rst::material* material = nullptr;
  const Texture* texture = nullptr;  // set only when the frame textures this object
  const mipmap* mips = nullptr;      // set only when it filters the texture trilinearly
  Eigen::Matrix4f model_view, model_view_projection;
  Eigen::Matrix3f normal_matrix;  // inverse transpose of model_view's 3 x 3 part
};

struct screen_vertex {
  Eigen::Vector3f screen;  // pixels, depth in [0, 1] (viewport.h)
  float w;                 // clip w, for perspective-correct interpolation
  Eigen::Vector3f color, normal, view_pos;
  Eigen::Vector2f uv;
};

struct screen_triangle {
  screen_vertex v[3];
  Eigen::Vector3f triangle_color;  // flat shading's colour; Phong's surface colour
  const object_context* object;
  float mean_depth() const { return (v[0].screen.z() + v[1].screen.z() + v[2].screen.z()) / 3; }
};

// The buffers of one frame; those the effects do not need stay empty.
struct frame_buffers {
  int width = 0, height = 0, samples = 1;
  std::vector<Eigen::Vector3f> color;
  std::vector<float> depth;                   // depth_test: one per sample
  std::vector<Eigen::Vector3f> sample_color;  // multisample: one per sample
  std::optional<exact_samples> pattern;       // multisample
  std::vector<Eigen::Vector2f> sample_offsets;
  std::vector<view_light> lights;  // lit shading
  // Pixel (x, y) with +y up; row 0 of the buffers is the top of the image.
  size_t index(int x, int y) const { return size_t(height - 1 - y) * size_t(width) + size_t(x); }
};

// The vertex stage for mesh vertex i: clip position and the attributes the effects read.
template <int Code>
clip_vertex transform_vertex(const object_context& o, int i) {
  constexpr effect_set F = decode(Code);
  const mesh& m = o.object->mesh;
  const Eigen::Vector4f p = m.positions[i].homogeneous();
  clip_vertex v;
  v.position = o.model_view_projection * p;
  v.color = m.colors.empty() ? o.object->color : m.colors[i];
  if constexpr (F.lit()) {
    v.view_pos = (o.model_view * p).head<3>();
    if (!m.normals.empty()) v.normal = (o.normal_matrix * m.normals[i]).normalized();
  }
  if constexpr (F.texture != texture_filter::none)
    if (o.texture) v.tex_coords = m.uvs[i];
  return v;
}

// The face normal in view space, turned towards the eye.
inline Eigen::Vector3f facing_normal(const clip_vertex (&v)[3]) {
  Eigen::Vector3f n = (v[1].view_pos - v[0].view_pos).cross(v[2].view_pos - v[0].view_pos).normalized();
  return n.dot(-v[0].view_pos) < 0 ? Eigen::Vector3f(-n) : n;
}

// Per-triangle shading before clipping: the flat colour, Gouraud's vertex colours, the face
// normal for a lit mesh without normals. Returns the triangle colour.
template <int Code>
Eigen::Vector3f shade_triangle(const object_context& o, const std::vector<view_light>& lights, clip_vertex (&v)[3]) {
  constexpr effect_set F = decode(Code);
  const Eigen::Vector3f mean_color = (v[0].color + v[1].color + v[2].color) / 3;
  if constexpr (F.lit()) {
    const bool needs_vertex_normals = F.shade == shade_model::gouraud_lit || F.shade == shade_model::phong_lit;
    if (needs_vertex_normals && o.object->mesh.normals.empty()) {
      const Eigen::Vector3f n = facing_normal(v);
      for (clip_vertex& c : v) c.normal = n;
    }
    if constexpr (F.shade == shade_model::flat_lit)
      return blinn_phong(*o.material, mean_color, lights, (v[0].view_pos + v[1].view_pos + v[2].view_pos) / 3,
                         facing_normal(v));
    if constexpr (F.shade == shade_model::gouraud_lit)
      for (clip_vertex& c : v) c.color = blinn_phong(*o.material, c.color, lights, c.view_pos, c.normal);
  }
  return mean_color;
}

// The divide and the viewport; false when a coordinate is not finite (w = 0 without clipping).
inline bool to_screen(const clip_vertex& c, int width, int height, screen_vertex& s) {
  const Eigen::Vector3f ndc = c.position.head<3>() / c.position.w();
  s = {viewport(ndc, width, height), c.position.w(), c.color, c.normal, c.view_pos, c.tex_coords};
  return s.screen.allFinite();
}

// Screen-space barycentric coordinates as affine functions of the sample position.
struct barycentric_plane {
  double a[3], b[3], c[3];  // alpha = a[0] x + b[0] y + c[0], beta likewise, depth likewise

  bool set(const screen_triangle& t) {
    const double x0 = t.v[0].screen.x(), y0 = t.v[0].screen.y(), x1 = t.v[1].screen.x(), y1 = t.v[1].screen.y();
    const double x2 = t.v[2].screen.x(), y2 = t.v[2].screen.y();
    const double area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    if (!(area != 0)) return false;
    a[0] = (y1 - y2) / area, b[0] = (x2 - x1) / area, c[0] = (x1 * y2 - x2 * y1) / area;
    a[1] = (y2 - y0) / area, b[1] = (x0 - x2) / area, c[1] = (x2 * y0 - x0 * y2) / area;
    const double z0 = t.v[0].screen.z(), z1 = t.v[1].screen.z(), z2 = t.v[2].screen.z();
    // depth = z2 + alpha (z0 - z2) + beta (z1 - z2)
    a[2] = a[0] * (z0 - z2) + a[1] * (z1 - z2);
    b[2] = b[0] * (z0 - z2) + b[1] * (z1 - z2);
    c[2] = z2 + c[0] * (z0 - z2) + c[1] * (z1 - z2);
    return true;
  }
  double alpha(double x, double y) const { return a[0] * x + b[0] * y + c[0]; }
  double beta(double x, double y) const { return a[1] * x + b[1] * y + c[1]; }
  float depth(double x, double y) const { return float(a[2] * x + b[2] * y + c[2]); }
};

// The colour of the fragment at (x, y), interpolating only what shading S and filter T read.
template <shade_model S, texture_filter T>
Eigen::Vector3f shade_fragment(const screen_triangle& t, const frame_buffers& fb, const barycentric_plane& p, double x,
                               double y, pipeline_counters& counters) {
  ++counters.fragments_shaded;
  constexpr bool flat = S == shade_model::flat || S == shade_model::flat_lit;
  if constexpr (flat && T == texture_filter::none) {
    return t.triangle_color;
  } else {
    const float w[3] = {t.v[0].w, t.v[1].w, t.v[2].w};
    auto weights_at = [&](double sx, double sy) {
      const float alpha = float(p.alpha(sx, sy)), beta = float(p.beta(sx, sy));
      return perspective_weights(alpha, beta, 1 - alpha - beta, w);
    };
    const std::array<float, 3> k = weights_at(x, y);
    auto interpolate = [&](auto member) { return k[0] * (t.v[0].*member) + k[1] * (t.v[1].*member) + k[2] * (t.v[2].*member); };
    Eigen::Vector3f color;
    if constexpr (flat) {
      color = t.triangle_color;
    } else if constexpr (S == shade_model::phong_lit) {
      ++counters.normals_interpolated, ++counters.view_positions_interpolated;
      const Eigen::Vector3f n = interpolate(&screen_vertex::normal).normalized();
      color = blinn_phong(*t.object->material, t.triangle_color, fb.lights, interpolate(&screen_vertex::view_pos), n);
    } else {
      ++counters.colors_interpolated;
      color = interpolate(&screen_vertex::color);
    }
    if constexpr (T == texture_filter::trilinear) {
      // The footprint from the uvs of the next pixel in x and in y, as a GPU takes them from a
      // 2 x 2 quad of fragments: three uvs interpolated.
      counters.uvs_interpolated += 3;
      const Eigen::Vector2f uv = interpolate(&screen_vertex::uv);
      auto uv_at = [&](double sx, double sy) {
        const std::array<float, 3> q = weights_at(sx, sy);
        return Eigen::Vector2f(q[0] * t.v[0].uv + q[1] * t.v[1].uv + q[2] * t.v[2].uv);
      };
      const Eigen::Vector2f duv_dx = uv_at(x + 1, y) - uv, duv_dy = uv_at(x, y + 1) - uv;
      color = color.cwiseProduct(t.object->mips->sample_trilinear(uv, duv_dx, duv_dy) / 255.0f);
    } else if constexpr (T != texture_filter::none) {
      ++counters.uvs_interpolated;
      const Eigen::Vector2f uv = interpolate(&screen_vertex::uv);
      color = color.cwiseProduct(sample_texture<T>(*t.object->texture, uv.x(), uv.y()) / 255.0f);
    }
    return color;
  }
}

// Coverage from the exact core, the depth test when there is one, and the fragment's colour;
// with multisampling the colour is computed once per pixel (at its centre) and stored in the
// covered samples that pass the depth test.
template <bool DepthTest, bool Multisample, shade_model S, texture_filter T>
void rasterize_triangle(const screen_triangle& t, frame_buffers& fb, pipeline_counters& counters) {
  barycentric_plane p;
  if (!p.set(t)) return;
  const exact_triangle coverage(t.v[0].screen.head<2>().cast<double>(), t.v[1].screen.head<2>().cast<double>(),
                                t.v[2].screen.head<2>().cast<double>());
  if constexpr (!Multisample) {
    for_each_covered_span(coverage, fb.width, fb.height, [&](int y, int x0, int x1) {
      counters.samples_covered += size_t(x1 - x0);
      for (int x = x0; x < x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        const size_t i = fb.index(x, y);
        if constexpr (DepthTest) {
          ++counters.depth_tests;
          const float z = p.depth(px, py);
          if (!(z < fb.depth[i])) continue;
          fb.depth[i] = z;
        }
        fb.color[i] = shade_fragment<S, T>(t, fb, p, px, py, counters);
      }
    });
  } else {
    const size_t n = size_t(fb.samples);
    int shaded_x = -1, shaded_y = -1;
    Eigen::Vector3f color;
    for_each_covered_sample(coverage, *fb.pattern, fb.width, fb.height, [&](int x, int y, int s) {
      ++counters.samples_covered;
      const size_t i = fb.index(x, y) * n + size_t(s);
      if constexpr (DepthTest) {
        ++counters.depth_tests;
        const float z = p.depth(x + fb.sample_offsets[s].x(), y + fb.sample_offsets[s].y());
        if (!(z < fb.depth[i])) return;
        fb.depth[i] = z;
      }
      if (x != shaded_x || y != shaded_y) {
        color = shade_fragment<S, T>(t, fb, p, x + 0.5, y + 0.5, counters);
        shaded_x = x, shaded_y = y;
      }
      fb.sample_color[i] = color;
    });
  }
}

// A wireframe: the edges of a polygon (a triangle, or a triangle clipped at the near plane) as
// one-pixel lines (line.h) in the triangle's colour; a clipped polygon's fan diagonals are not
// edges.
inline void draw_outline(const screen_vertex* v, size_t count, const Eigen::Vector3f& color, frame_buffers& fb,
                         pipeline_counters& counters) {
  for (size_t k = 0; k < count; ++k)
    draw_line(v[k].screen.head<2>(), v[(k + 1) % count].screen.head<2>(), fb.width, fb.height, [&](int x, int y) {
      ++counters.fragments_shaded;
      fb.color[fb.index(x, y)] = color;
    });
}

}  // namespace rst::pipeline
