#include "mesh_triangles.h"

namespace rst {

std::vector<Triangle> mesh_triangles(const mesh& m, const Eigen::Vector3f& color) {
  std::vector<Triangle> out(m.indices.size());
  for (size_t i = 0; i < m.indices.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const int j = m.indices[i][k];
      Triangle& t = out[i];
      t.setVertex(k, m.positions.at(j));
      if (!m.normals.empty()) t.setNormal(k, m.normals.at(j));
      if (!m.uvs.empty()) t.setTexCoord(k, m.uvs.at(j).x(), m.uvs.at(j).y());
      const Eigen::Vector3f c = m.colors.empty() ? color : m.colors.at(j);
      t.setColor(k, c.x(), c.y(), c.z());
    }
  return out;
}

std::vector<Triangle*> triangle_pointers(std::vector<Triangle>& triangles) {
  std::vector<Triangle*> out;
  out.reserve(triangles.size());
  for (Triangle& t : triangles) out.push_back(&t);
  return out;
}

}  // namespace rst
