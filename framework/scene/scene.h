#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "mesh.h"

// A scene as a scene file describes it (docs/students/scenes.md): what to draw, from where, and the
// effects it calls for. Every default of the format is a default member initializer below and
// nowhere else; the loader (scene_loader.h) starts from these values.
namespace rst {

// The camera in the kit's conventions (docs/students/conventions.md): right-handed world, the camera looks
// from eye towards target with up roughly +y; near and far are positive distances.
struct camera {
  Eigen::Vector3f eye{0, 0, 5};
  Eigen::Vector3f target{0, 0, 0};
  Eigen::Vector3f up{0, 1, 0};
  float fov_y_degrees = 45;
  float near = 0.1f;
  float far = 50;
};

// Applied to an object's vertices as translate * rotate * scale (scale first).
struct transform {
  Eigen::Vector3f translate{0, 0, 0};
  Eigen::Vector3f rotate_axis{0, 0, 1};
  float rotate_degrees = 0;  // counter-clockwise seen from the tip of the axis
  Eigen::Vector3f scale{1, 1, 1};
};

// The model matrix of a transform (identity for the default transform, exactly).
Eigen::Matrix4f model_matrix(const transform& t);

// Blinn-Phong coefficients.
struct material {
  Eigen::Vector3f ka{0.005f, 0.005f, 0.005f};
  Eigen::Vector3f kd{0.5f, 0.5f, 0.5f};
  Eigen::Vector3f ks{0.7937f, 0.7937f, 0.7937f};
  float shininess = 150;
};

// Where an object's mesh came from (the mesh itself is always resolved at load time).
enum class mesh_source { triangles, obj, procedural };

struct object {
  std::string name;  // optional in the file; "objects[i]" when absent
  mesh_source source = mesh_source::triangles;
  std::string obj_path;  // mesh_source::obj: the file, resolved against the scene file's folder
  rst::mesh mesh;
  rst::transform transform;
  Eigen::Vector3f color{255, 255, 255};  // RGB 0..255; per-vertex colours, when given, win
  std::optional<rst::material> material;
  std::optional<std::string> texture;  // an image file, resolved against the scene file's folder
};

struct light {
  Eigen::Vector3f position{20, 20, 20};
  Eigen::Vector3f intensity{500, 500, 500};
};

enum class visibility { none, painter, depth_test };
enum class shading { none, flat, gouraud, phong };
enum class lighting { none, blinn_phong };
enum class texture_filter { none, nearest, bilinear, trilinear };

// What the scene calls for; the defaults call for nothing beyond filled triangles in draw order.
struct effects {
  rst::visibility visibility = rst::visibility::none;
  int msaa = 1;  // samples per pixel: 1, 2, 4, 8 or 16 (standard positions, sample_pattern.h)
  bool clipping = false;
  bool wireframe = false;
  rst::shading shading = rst::shading::none;
  rst::lighting lighting = rst::lighting::none;
  texture_filter texture = texture_filter::none;
};

struct scene {
  int width = 700;
  int height = 700;
  rst::camera camera;
  std::vector<object> objects;
  std::vector<light> lights;
  rst::effects effects;
};

// The names the scene format uses for the enumerations (scene_loader.cpp parses them, docs and
// messages print them): index = enumerator value.
const std::vector<std::string>& visibility_names();
const std::vector<std::string>& shading_names();
const std::vector<std::string>& lighting_names();
const std::vector<std::string>& texture_filter_names();
// The allowed values of effects.msaa.
const std::vector<int>& msaa_values();

}  // namespace rst
