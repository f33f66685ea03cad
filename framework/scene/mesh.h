#pragma once

#include <Eigen/Core>
#include <vector>

namespace rst {

// An indexed triangle mesh. positions and indices are always present; colors (RGB 0..255),
// normals and uvs are either empty or hold one entry per position. Triangles are
// counter-clockwise seen from outside (the side the normals point to).
struct mesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3i> indices;
  std::vector<Eigen::Vector3f> colors;
  std::vector<Eigen::Vector3f> normals;
  std::vector<Eigen::Vector2f> uvs;
};

}  // namespace rst
