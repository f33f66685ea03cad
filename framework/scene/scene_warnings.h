#pragma once

#include <string>
#include <vector>

#include "scene.h"

// What a scene needs and does not call for, and what it calls for and cannot use
// (docs/students/effects.md). Written once here; render_scene and the apps' --scene print them.
namespace rst {

struct scene_message {
  enum class level { warning, note };
  // warning: the content needs an effect the scene does not call for (the message names it);
  // note: the scene calls for an effect its content cannot use, or one the pipeline reduces.
  level kind;
  std::string text;
};

// "warning: ..." or "note: ...".
std::string to_string(const scene_message& m);

// The checks of docs/students/effects.md: overlapping triangles without depth_test (from exact coverage,
// where a pixel covered twice is a real overlap, since triangles that share an edge never both
// cover a sample), a texture without texture coordinates or without a texture filter, triangles
// behind the near plane without clipping; notes for lighting without a shading, lights or
// normals, shading without lighting, a filter without a texture, clipping with nothing to clip,
// and the effects a wireframe does not use.
std::vector<scene_message> check_scene(const scene& s);
// The same for a renderer that draws s.effects where the scene file called for `called_for` (an
// app's --scene): a note on an effect needs the effect called for as well as drawn.
std::vector<scene_message> check_scene(const scene& s, const effects& called_for);

// The effects a scene calls for (fields that differ from the defaults) that a renderer drawing
// `drawn` does not draw, one line each, e.g. "effects.shading: phong is not drawn (drawn: none)".
std::vector<std::string> ignored_effects(const effects& wanted, const effects& drawn);

}  // namespace rst
