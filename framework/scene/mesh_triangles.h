#pragma once

#include <Eigen/Core>
#include <vector>

#include "mesh.h"
#include "triangle.h"

namespace rst {

// A mesh as the course's triangle list (for rasterizer::draw(std::vector<Triangle*>&)): each
// triangle with its model-space positions, normals and uvs (zero where the mesh has none), and
// the mesh's colours, or `color` (RGB 0..255) when it has none.
std::vector<Triangle> mesh_triangles(const mesh& m, const Eigen::Vector3f& color);

// Pointers to each triangle of the list, in order, as the course's draw() takes them.
std::vector<Triangle*> triangle_pointers(std::vector<Triangle>& triangles);

}  // namespace rst
