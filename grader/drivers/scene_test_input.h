#pragma once

// A "scene" input of a grader test (grader/tests/README.md): a scene in the scene format
// (docs/students/scenes.md, read with rst::parse_scene) plus what that format cannot say. What the driver
// draws of the scene is decided here, once, for the trusted loader (grader/test_spec.cpp, at load
// time: a scene the driver cannot draw is refused there) and for the drivers (scene_input.h).
//
// The driver draws through the course's matrices (scene_course_draw.h): a wireframe when the
// scene calls for effects.wireframe, else filled triangles with the z-buffer, near-plane clipping
// always, at one sample per pixel or, with effects.msaa 4 and "sample_pattern": "grid", at the
// course's 2 x 2 grid (A2T3, a2 --msaa). It has no painter, shading, lighting or texture, so a
// scene that calls for one, or has lights, materials or textures, is refused rather than drawn
// without them; and an OBJ file is refused because the driver gets the scene inline, without the
// files it names.

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "scene.h"
#include "scene_course_draw.h"
#include "scene_warnings.h"

namespace scene_test {

// A scene input the driver cannot draw. `field` is the JSON path below "input." (as in
// "scene.effects.shading" or "sample_pattern").
struct refused : std::runtime_error {
  refused(std::string field_, const std::string& what) : std::runtime_error(what), field(std::move(field_)) {}
  std::string field;
};

struct drawing {
  bool filled = false;  // filled triangles with the z-buffer; false: a wireframe
  int samples = 1;      // 1, or 4 on the 2 x 2 grid
  size_t triangles = 0;  // in the scene, before clipping
};

inline rst::Primitive primitive(const drawing& d) { return d.filled ? rst::Primitive::Triangle : rst::Primitive::Line; }

// What the driver draws of scene s, given the test's input (for "sample_pattern"); throws refused.
inline drawing drawing_of(const rst::scene& s, const nlohmann::json& input) {
  drawing d;
  d.filled = !s.effects.wireframe;
  const bool grid = input.contains("sample_pattern");
  if (grid && input["sample_pattern"] != "grid")
    throw refused("sample_pattern", "expected \"grid\" (the course's 2 x 2 grid, with effects.msaa 4)");
  if (grid && !(d.filled && s.effects.msaa == 4))
    throw refused("sample_pattern", "the 2 x 2 grid is for filled triangles with effects.msaa 4");
  if (d.filled && s.effects.msaa > 1) {
    if (!grid)
      throw refused("scene.effects.msaa",
                    std::to_string(s.effects.msaa) +
                        " samples at the standard positions are not drawn: the grader draws 4 samples on the "
                        "course's 2 x 2 grid (A2T3); give effects.msaa 4 with \"sample_pattern\": \"grid\"");
    d.samples = 4;
  }
  for (const std::string& ignored : rst::ignored_effects(s.effects, rst::course_drawn_effects(d.samples, primitive(d)))) {
    const size_t colon = ignored.find(": ");
    throw refused("scene." + ignored.substr(0, colon),
                  ignored.substr(colon + 2) + "; a test's scene calls only for what the driver draws (" +
                      (d.filled ? "filled triangles with the z-buffer" : "a wireframe") + ")");
  }
  if (!s.lights.empty()) throw refused("scene.lights", "the driver draws no lighting; a test's scene has no lights");
  for (size_t i = 0; i < s.objects.size(); ++i) {
    const rst::object& o = s.objects[i];
    const std::string at = "scene.objects[" + std::to_string(i) + "].";
    if (o.source == rst::mesh_source::obj)
      throw refused(at + "obj",
                    "the driver gets the scene inline, without the files it names; give the mesh as \"triangles\" "
                    "or \"mesh\"");
    if (o.material) throw refused(at + "material", "the driver draws no lighting; a test's scene has no materials");
    if (o.texture) throw refused(at + "texture", "the driver draws no textures; a test's scene has none");
    d.triangles += o.mesh.indices.size();
  }
  return d;
}

}  // namespace scene_test
