#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "effect_set.h"
#include "pipeline_counters.h"
#include "scene.h"

// The kit's scene renderer (docs/students/effects.md): a pipeline compiled for each effect set
// (effect_set.h) and chosen at run time from the scene's effects. Buffers no effect needs are not
// allocated, attributes the shading does not read are not interpolated, stages nothing calls for
// do not run; the counters of each frame show it.
class Texture;  // texture.h, the course's class
namespace rst {
class mipmap;  // mipmap.h
}

namespace rst {

struct render_output {
  int width = 0, height = 0;
  std::vector<Eigen::Vector3f> frame_buffer;  // RGB 0..255, row 0 = the top of the image (image_io.h)
  pipeline_counters counters;
};

class scene_renderer {
 public:
  // Loads the textures the scene's effects use (throws std::runtime_error naming a texture file
  // that cannot be read). The scene is copied.
  explicit scene_renderer(const scene& s);
  ~scene_renderer();

  // One frame, from nothing: the buffers are allocated and released per frame.
  render_output render() const;

  const rst::effect_set& effects() const { return effects_; }

  // For the pipeline's stages: the scene and object i's texture (null unless the scene calls for
  // a texture filter and the object has a texture and texture coordinates).
  const rst::scene& scene() const { return scene_; }
  const ::Texture* texture(size_t object) const { return textures_[object].get(); }
  // Object i's mipmap: only for the trilinear filter, built when the renderer is made.
  const rst::mipmap* mipmap_of(size_t object) const { return mipmaps_[object].get(); }

 private:
  rst::scene scene_;
  rst::effect_set effects_;
  std::vector<std::unique_ptr<::Texture>> textures_;
  std::vector<std::unique_ptr<rst::mipmap>> mipmaps_;
};

}  // namespace rst
