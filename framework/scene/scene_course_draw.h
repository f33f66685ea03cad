#pragma once

#include <Eigen/Core>
#include <functional>

#include "rasterizer.h"
#include "scene.h"

namespace rst {

// The assignment's task functions that turn a scene into the course API's matrices.
struct course_tasks {
  std::function<Eigen::Matrix4f(float angle)> model;  // the app's rotation (A1T1, or A1T3)
  std::function<Eigen::Matrix4f(float eye_fov, float aspect_ratio, float zNear, float zFar)> projection;  // A1T2
  std::function<Eigen::Matrix4f(Eigen::Vector3f eye, Eigen::Vector3f gaze, Eigen::Vector3f up)> look_at;  // A1T4
  bool always_look_at = false;  // also for the course camera (a1 --lookat)
};

// The effects scene_course_draw draws with a rasterizer set up so and this primitive: the course
// API clips at the near plane, fills with the z-buffer, draws lines without it, and samples with
// the rasterizer's pattern; it has no painter, shading, lighting or texture.
effects course_drawn_effects(const rasterizer& r, Primitive type);
// The same for a rasterizer with `samples` samples per pixel (inline: the grader's test loader
// uses it without linking the rasterizer).
inline effects course_drawn_effects(int samples, Primitive type) {
  effects drawn;
  drawn.wireframe = type == Primitive::Line;
  drawn.visibility = type == Primitive::Triangle ? visibility::depth_test : visibility::none;
  drawn.msaa = samples;
  drawn.clipping = true;
  return drawn;
}

// True when the camera is the course's: looking down -z with +y up, whose view matrix is the
// translation by -eye of camera.h.
bool is_course_camera(const camera& c);

// The course's matrices for a scene, as scene_course_draw::draw sets them: the view is camera.h's
// get_view_matrix(eye) for the course camera (and not tasks.always_look_at), else
// tasks.look_at(eye, gaze, up); the projection tasks.projection(fov, width / height, near, far);
// an object's model its transform times tasks.model(angle).
Eigen::Matrix4f course_view_matrix(const scene& s, const course_tasks& tasks);
Eigen::Matrix4f course_projection_matrix(const scene& s, const course_tasks& tasks);
Eigen::Matrix4f course_model_matrix(const object& o, const course_tasks& tasks, float angle);
// An object's vertex colours: the mesh's per-vertex colours, else the object's colour.
std::vector<Eigen::Vector3f> course_vertex_colors(const object& o);

// Draws a scene with the course API (rasterizer.h): each object with model = its transform times
// tasks.model(angle), view = camera.h's get_view_matrix(eye) for the course camera and
// tasks.look_at(eye, gaze, up) for any other, projection = tasks.projection(fov, width / height,
// near, far). Colours: the mesh's per-vertex colours, else the object's colour. The buffers are
// loaded once, at construction; effects are the caller's to set up (sample pattern, primitive).
class scene_course_draw {
 public:
  scene_course_draw(rasterizer& r, const scene& s, course_tasks tasks);
  void draw(float angle, Primitive type);

 private:
  struct loaded_object {
    pos_buf_id positions;
    ind_buf_id indices;
    col_buf_id colors;
    const object* source;
  };
  rasterizer& r_;
  const scene& scene_;
  course_tasks tasks_;
  std::vector<loaded_object> objects_;
};

}  // namespace rst
