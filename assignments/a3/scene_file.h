#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "a1.h"
#include "camera.h"
#include "mesh_triangles.h"
#include "modes.h"
#include "rasterizer.h"
#include "scene.h"
#include "scene_course_draw.h"
#include "scene_loader.h"
#include "scene_warnings.h"

// a3 --scene FILE: a scene file's objects (meshes with their normals and uvs, colours,
// transforms, texture files) and camera (docs/students/scenes.md), shaded by the mode's shader. The lights
// and coefficients stay A3's (a3_shading, in view space); the scene's lights, materials and
// effects are not used. In the texture mode an object's own texture replaces the colour texture.
namespace a3_scene {

class scene_file_draw {
 public:
  scene_file_draw(const std::string& path, const std::string& mode) : scene_(rst::load_scene(path)) {
    // Said on stderr, as the other apps' --scene do: what of the scene's effects a3 does not draw.
    for (const std::string& ignored : rst::ignored_effects(scene_.effects, drawn_effects()))
      std::fprintf(stderr, "a3: ignores %s\n", ignored.c_str());
    if (!scene_.lights.empty())
      std::fprintf(stderr, "a3: draws with A3's own lights; the scene's %zu are not used\n", scene_.lights.size());
    for (const rst::object& o : scene_.objects) {
      triangles_.push_back(rst::mesh_triangles(o.mesh, o.color));
      textures_.push_back(mode == "texture" && o.texture ? std::optional<Texture>(Texture(*o.texture)) : mode_texture(mode));
    }
  }
  // What a3 draws: the depth test, near-plane clipping, one sample, the mode's shader per
  // fragment with A3's Blinn-Phong, the texture by the shader's lookup.
  static rst::effects drawn_effects() {
    rst::effects e;
    e.visibility = rst::visibility::depth_test;
    e.clipping = true;
    e.shading = rst::shading::phong;
    e.lighting = rst::lighting::blinn_phong;
    e.texture = rst::texture_filter::nearest;
    return e;
  }

  int width() const { return scene_.width; }
  int height() const { return scene_.height; }

  // One frame: each object turned by `angle` about y after its own transform. Call set_mode(r,
  // mode) once first.
  void render(rst::rasterizer& r, float angle) {
    const rst::camera& c = scene_.camera;
    r.clear(rst::Buffers::Color | rst::Buffers::Depth);
    r.set_view(rst::is_course_camera(c) ? get_view_matrix(c.eye)
                                        : get_view_matrix(c.eye, (c.target - c.eye).normalized(), c.up.normalized()));
    r.set_projection(get_projection_matrix(c.fov_y_degrees, float(scene_.width) / float(scene_.height), c.near, c.far));
    for (size_t i = 0; i < scene_.objects.size(); ++i) {
      if (textures_[i]) r.set_texture(*textures_[i]);
      r.set_model(rst::model_matrix(scene_.objects[i].transform) * turn_about_y(angle));
      r.draw(rst::triangle_pointers(triangles_[i]));
    }
  }

 private:
  rst::scene scene_;
  std::vector<std::vector<Triangle>> triangles_;
  std::vector<std::optional<Texture>> textures_;
};

}  // namespace a3_scene
