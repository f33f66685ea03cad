#pragma once

#include <string>

#include "mesh.h"

namespace rst {

// Reads a Wavefront OBJ file with tinyobjloader (polygons triangulated, every shape merged into
// one mesh). Normals and uvs are kept when every corner has them. Throws std::runtime_error
// naming the file when it is missing or malformed, or holds no triangle.
mesh load_obj(const std::string& path);

}  // namespace rst
