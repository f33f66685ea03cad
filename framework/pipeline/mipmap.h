#pragma once

#include <Eigen/Core>
#include <vector>

#include "texture.h"

// A texture's mipmap (lecture 9) for trilinear filtering: level 0 is the texture, each next level
// half the size (rounded up), each of its texels the mean of the (up to) 2 x 2 texels below it — a
// box filter — down to 1 x 1; levels are 8-bit, as the texture is.
namespace rst {

class mipmap {
 public:
  explicit mipmap(const Texture& base);

  int levels() const { return int(levels_.size()); }
  const Texture& level(int i) const { return levels_[size_t(i)]; }

  // The level of detail of a footprint: log2 of the longer of the two screen axes' steps in
  // texels of level 0 (duv_dx, duv_dy: how u, v change from a pixel to its neighbour in x and y),
  // as OpenGL computes it; negative when a texel covers more than a pixel.
  float level_of_detail(const Eigen::Vector2f& duv_dx, const Eigen::Vector2f& duv_dy) const;

  // Trilinear: bilinear lookups (texture_sampling.h) in the two levels around the footprint's
  // level of detail, blended by its fraction; level 0 bilinear when magnified. RGB 0..255.
  Eigen::Vector3f sample_trilinear(const Eigen::Vector2f& uv, const Eigen::Vector2f& duv_dx,
                                   const Eigen::Vector2f& duv_dy) const;

 private:
  std::vector<Texture> levels_;
};

}  // namespace rst
