#pragma once

#include "scene.h"

// The effects a scene pipeline is compiled for (effects_pipeline.h): a compile-time flag set,
// encoded as one integer so that the dispatcher can enumerate every combination by a template
// parameter pack instead of a hand-kept list of instantiations.
namespace rst {

// Shading and lighting as the pipeline evaluates them, one enumeration, because lighting does
// nothing without a shading that evaluates it, and Gouraud or Phong shading without lighting is
// the vertex colours interpolated, which is shade_model::none:
//   none         the vertex colours, interpolated across the triangle
//   flat         one colour per triangle: the mean of its vertex colours
//   flat_lit     one colour per triangle: Blinn-Phong at its centroid with its face normal
//   gouraud_lit  Blinn-Phong at the vertices, the colours interpolated
//   phong_lit    the normals and view positions interpolated, Blinn-Phong per fragment
enum class shade_model { none, flat, flat_lit, gouraud_lit, phong_lit };

struct effect_set {
  rst::visibility visibility = rst::visibility::none;
  bool multisample = false;  // more than one sample per pixel (the count is chosen at run time)
  bool clipping = false;
  bool wireframe = false;
  shade_model shade = shade_model::none;
  texture_filter texture = texture_filter::none;

  constexpr bool depth_test() const { return visibility == rst::visibility::depth_test; }
  constexpr bool painter() const { return visibility == rst::visibility::painter; }
  constexpr bool lit() const {
    return shade == shade_model::flat_lit || shade == shade_model::gouraud_lit || shade == shade_model::phong_lit;
  }
  constexpr bool operator==(const effect_set& o) const {
    return visibility == o.visibility && multisample == o.multisample && clipping == o.clipping &&
           wireframe == o.wireframe && shade == o.shade && texture == o.texture;
  }
};

// Mixed-radix code of an effect set: 3 visibilities x 2 x 2 x 2 x 5 shade models x 4 filters.
inline constexpr int effect_set_codes = 3 * 2 * 2 * 2 * 5 * 4;

constexpr int encode(const effect_set& f) {
  int c = int(f.visibility);
  c = c * 2 + int(f.multisample);
  c = c * 2 + int(f.clipping);
  c = c * 2 + int(f.wireframe);
  c = c * 5 + int(f.shade);
  return c * 4 + int(f.texture);
}

constexpr effect_set decode(int code) {
  effect_set f;
  f.texture = texture_filter(code % 4), code /= 4;
  f.shade = shade_model(code % 5), code /= 5;
  f.wireframe = code % 2 != 0, code /= 2;
  f.clipping = code % 2 != 0, code /= 2;
  f.multisample = code % 2 != 0, code /= 2;
  f.visibility = rst::visibility(code);
  return f;
}

// The sets the pipeline is compiled for. A wireframe draws each triangle's edges as one-pixel
// lines in the triangle's colour: clipping applies to it, visibility, multisampling, shading and
// texturing do not (the pipeline runs them as off).
constexpr bool is_compiled(const effect_set& f) {
  return !f.wireframe || (f.visibility == rst::visibility::none && !f.multisample && f.shade == shade_model::none &&
                          f.texture == texture_filter::none);
}

constexpr int compiled_effect_sets() {
  int n = 0;
  for (int c = 0; c < effect_set_codes; ++c) n += is_compiled(decode(c));
  return n;
}

// What the pipeline runs for a scene's effects: the reductions above (scene_warnings.h notes
// each effect the scene calls for that they drop).
effect_set pipeline_effects(const effects& e);

}  // namespace rst
