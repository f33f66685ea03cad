#pragma once

#include <stdexcept>
#include <string>

#include "scene.h"

namespace rst {

// A scene file that cannot be used. The message names the file, the JSON path of the field
// (as in "objects[2].transform.rotate.axis") and what was expected there.
struct scene_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads a scene file (docs/students/scenes.md). OBJ and texture paths are relative to the file's folder;
// OBJ meshes and procedural meshes are built here, so every object of the result has its mesh.
scene load_scene(const std::string& path);

// The same from JSON text; `file` names it in messages and its folder resolves relative paths.
scene parse_scene(const std::string& json_text, const std::string& file);

}  // namespace rst
