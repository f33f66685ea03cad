#include "effects_pipeline.h"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <limits>
#include <utility>

#include "camera_matrices.h"
#include "pipeline_stages.h"
#include "mipmap.h"
#include "texture.h"

namespace rst {

namespace {

using namespace pipeline;

// Draws one screen triangle with the fragment stage for the frame's effects; an object without a
// texture in a textured frame takes the untextured stage.
template <int Code>
void rasterize(const screen_triangle& t, frame_buffers& fb, pipeline_counters& counters) {
  constexpr effect_set F = decode(Code);
  if constexpr (F.wireframe) {
    draw_outline(t.v, 3, t.triangle_color, fb, counters);
  } else if constexpr (F.texture != texture_filter::none) {
    if (t.object->texture)
      rasterize_triangle<F.depth_test(), F.multisample, F.shade, F.texture>(t, fb, counters);
    else
      rasterize_triangle<F.depth_test(), F.multisample, F.shade, texture_filter::none>(t, fb, counters);
  } else {
    rasterize_triangle<F.depth_test(), F.multisample, F.shade, texture_filter::none>(t, fb, counters);
  }
}

// The buffers of a frame, each only when an effect needs it.
template <int Code>
void allocate(const scene& s, frame_buffers& fb, pipeline_counters& counters) {
  constexpr effect_set F = decode(Code);
  fb.width = s.width, fb.height = s.height;
  const size_t pixels = size_t(s.width) * size_t(s.height);
  fb.color.assign(pixels, Eigen::Vector3f::Zero());
  counters.color_buffer_bytes = pixels * sizeof(Eigen::Vector3f);
  if constexpr (F.multisample) {
    const sample_pattern pattern = sample_pattern::standard(s.effects.msaa);
    fb.samples = pattern.count();
    fb.pattern.emplace(pattern);
    fb.sample_offsets = pattern.offsets;
    fb.sample_color.assign(pixels * size_t(fb.samples), Eigen::Vector3f::Zero());
    counters.sample_buffer_bytes = fb.sample_color.size() * sizeof(Eigen::Vector3f);
  }
  if constexpr (F.depth_test()) {
    fb.depth.assign(pixels * size_t(fb.samples), std::numeric_limits<float>::infinity());
    counters.depth_buffer_bytes = fb.depth.size() * sizeof(float);
  }
}

// One frame for the effect set with this code.
template <int Code>
void render_frame(const scene_renderer& renderer, render_output& out) {
  constexpr effect_set F = decode(Code);
  const scene& s = renderer.scene();
  pipeline_counters& counters = out.counters;
  frame_buffers fb;
  allocate<Code>(s, fb, counters);

  const Eigen::Matrix4f view = view_matrix(s.camera);
  const Eigen::Matrix4f view_projection = projection_matrix(s.camera, float(s.width) / float(s.height)) * view;
  if constexpr (F.lit())
    for (const light& l : s.lights) fb.lights.push_back({(view * l.position.homogeneous()).head<3>(), l.intensity});

  std::vector<screen_triangle> painter_list;
  std::vector<object_context> contexts(s.objects.size());
  static const material default_material;
  for (size_t k = 0; k < s.objects.size(); ++k) {
    const object& obj = s.objects[k];
    object_context& o = contexts[k];
    o.object = &obj;
    o.material = obj.material ? &*obj.material : &default_material;
    if constexpr (F.texture != texture_filter::none) o.texture = renderer.texture(k);
    if constexpr (F.texture == texture_filter::trilinear) o.mips = renderer.mipmap_of(k);
    const Eigen::Matrix4f model = model_matrix(obj.transform);
    o.model_view = view * model;
    o.model_view_projection = view_projection * model;
    if constexpr (F.lit()) o.normal_matrix = o.model_view.topLeftCorner<3, 3>().inverse().transpose();

    for (const Eigen::Vector3i& tri : obj.mesh.indices) {
      ++counters.triangles_in;
      clip_vertex v[3] = {transform_vertex<Code>(o, tri[0]), transform_vertex<Code>(o, tri[1]),
                          transform_vertex<Code>(o, tri[2])};
      screen_triangle t;
      t.object = &o;
      t.triangle_color = shade_triangle<Code>(o, fb.lights, v);
      auto emit = [&](const clip_vertex& a, const clip_vertex& b, const clip_vertex& c) {
        ++counters.triangles_after_clipping;
        if (!to_screen(a, s.width, s.height, t.v[0]) || !to_screen(b, s.width, s.height, t.v[1]) ||
            !to_screen(c, s.width, s.height, t.v[2]))
          return;
        if constexpr (F.painter())
          painter_list.push_back(t);
        else
          rasterize<Code>(t, fb, counters);
      };
      if constexpr (F.clipping && F.wireframe) {
        const std::vector<clip_vertex> polygon = clip_polygon({v[0], v[1], v[2]});
        if (polygon.size() < 3) continue;
        counters.triangles_after_clipping += polygon.size() - 2;
        screen_vertex outline[4];  // the near plane cuts a triangle into 3 or 4 vertices (clip.h)
        bool finite = true;
        for (size_t i = 0; i < polygon.size(); ++i) finite &= to_screen(polygon[i], s.width, s.height, outline[i]);
        if (finite) draw_outline(outline, polygon.size(), t.triangle_color, fb, counters);
      } else if constexpr (F.clipping) {
        const std::vector<clip_vertex> polygon = clip_polygon({v[0], v[1], v[2]});
        for (size_t i = 2; i < polygon.size(); ++i) emit(polygon[0], polygon[i - 1], polygon[i]);
      } else {
        emit(v[0], v[1], v[2]);
      }
    }
  }

  if constexpr (F.painter()) {
    // Back to front: larger depth is farther (viewport.h); ties keep the scene's order.
    std::stable_sort(painter_list.begin(), painter_list.end(),
                     [](const screen_triangle& a, const screen_triangle& b) { return a.mean_depth() > b.mean_depth(); });
    counters.triangle_list_bytes = painter_list.capacity() * sizeof(screen_triangle);
    for (const screen_triangle& t : painter_list) rasterize<Code>(t, fb, counters);
  }

  if constexpr (F.multisample) {
    const int n = fb.samples;
    for (size_t i = 0; i < fb.color.size(); ++i) {
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (int k = 0; k < n; ++k) sum += fb.sample_color[i * size_t(n) + size_t(k)];
      fb.color[i] = sum / float(n);
    }
  }
  out.width = s.width, out.height = s.height;
  out.frame_buffer = std::move(fb.color);
}

// The dispatcher: one entry per code, from a parameter pack over 0 .. effect_set_codes - 1, so
// that every compiled effect set has its pipeline without a list of instantiations. Codes of
// sets that are not compiled (effect_set.h, is_compiled) hold no pipeline.
using frame_function = void (*)(const scene_renderer&, render_output&);

template <int Code>
constexpr frame_function frame_function_for() {
  if constexpr (is_compiled(decode(Code)))
    return &render_frame<Code>;
  else
    return nullptr;
}

template <int... Codes>
constexpr std::array<frame_function, sizeof...(Codes)> make_dispatch_table(std::integer_sequence<int, Codes...>) {
  return {frame_function_for<Codes>()...};
}

// docs/students/effects.md counts them: 240 filled sets (3 visibilities x 2 x 2 x 5 shade models x 4
// filters) and 2 wireframes (clipping or not).
static_assert(compiled_effect_sets() == 242);

constexpr std::array<frame_function, effect_set_codes> dispatch_table =
    make_dispatch_table(std::make_integer_sequence<int, effect_set_codes>{});

}  // namespace

scene_renderer::scene_renderer(const rst::scene& s) : scene_(s), effects_(pipeline_effects(s.effects)) {
  textures_.resize(s.objects.size());
  mipmaps_.resize(s.objects.size());
  if (effects_.texture == texture_filter::none) return;
  for (size_t k = 0; k < s.objects.size(); ++k)
    if (s.objects[k].texture && !s.objects[k].mesh.uvs.empty()) {
      textures_[k] = std::make_unique<Texture>(*s.objects[k].texture);
      if (effects_.texture == texture_filter::trilinear) mipmaps_[k] = std::make_unique<mipmap>(*textures_[k]);
    }
}

scene_renderer::~scene_renderer() = default;

render_output scene_renderer::render() const {
  render_output out;
  dispatch_table[size_t(encode(effects_))](*this, out);
  return out;
}

}  // namespace rst
