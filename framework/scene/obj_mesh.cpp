#include "obj_mesh.h"

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include <stdexcept>

namespace rst {

mesh load_obj(const std::string& path) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config)) {
    std::string why = reader.Error();
    while (!why.empty() && why.back() == '\n') why.pop_back();
    throw std::runtime_error(fmt::format("{}: cannot read the OBJ file: {}", path, why.empty() ? "unknown error" : why));
  }
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  bool all_normals = true, all_uvs = true;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    for (const tinyobj::index_t& index : shape.mesh.indices) {
      all_normals = all_normals && index.normal_index >= 0;
      all_uvs = all_uvs && index.texcoord_index >= 0;
    }
  }
  mesh m;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    for (const tinyobj::index_t& index : shape.mesh.indices) {
      const auto& v = attrib.vertices;
      m.positions.emplace_back(v[3 * index.vertex_index], v[3 * index.vertex_index + 1], v[3 * index.vertex_index + 2]);
      if (all_normals) {
        const auto& n = attrib.normals;
        m.normals.push_back(Eigen::Vector3f(n[3 * index.normal_index], n[3 * index.normal_index + 1],
                                            n[3 * index.normal_index + 2])
                                .normalized());
      }
      if (all_uvs) m.uvs.emplace_back(attrib.texcoords[2 * index.texcoord_index], attrib.texcoords[2 * index.texcoord_index + 1]);
    }
  }
  if (m.positions.empty()) throw std::runtime_error(fmt::format("{}: the OBJ file holds no triangle", path));
  for (int i = 0; i + 2 < static_cast<int>(m.positions.size()); i += 3) m.indices.emplace_back(i, i + 1, i + 2);
  return m;
}

}  // namespace rst
