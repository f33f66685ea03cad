#include "scene_course_draw.h"

#include "camera.h"

namespace rst {

effects course_drawn_effects(const rasterizer& r, Primitive type) { return course_drawn_effects(r.pattern().count(), type); }

bool is_course_camera(const camera& c) {
  return (c.target - c.eye).normalized() == Eigen::Vector3f(0, 0, -1) && c.up.normalized() == Eigen::Vector3f(0, 1, 0);
}

Eigen::Matrix4f course_view_matrix(const scene& s, const course_tasks& tasks) {
  const camera& c = s.camera;
  return is_course_camera(c) && !tasks.always_look_at
             ? get_view_matrix(c.eye)
             : tasks.look_at(c.eye, (c.target - c.eye).normalized(), c.up.normalized());
}

Eigen::Matrix4f course_projection_matrix(const scene& s, const course_tasks& tasks) {
  const camera& c = s.camera;
  return tasks.projection(c.fov_y_degrees, float(s.width) / float(s.height), c.near, c.far);
}

Eigen::Matrix4f course_model_matrix(const object& o, const course_tasks& tasks, float angle) {
  return model_matrix(o.transform) * tasks.model(angle);
}

std::vector<Eigen::Vector3f> course_vertex_colors(const object& o) {
  std::vector<Eigen::Vector3f> colors = o.mesh.colors;
  if (colors.empty()) colors.assign(o.mesh.positions.size(), o.color);
  return colors;
}

scene_course_draw::scene_course_draw(rasterizer& r, const scene& s, course_tasks tasks)
    : r_(r), scene_(s), tasks_(std::move(tasks)) {
  for (const object& o : s.objects)
    objects_.push_back(
        {r.load_positions(o.mesh.positions), r.load_indices(o.mesh.indices), r.load_colors(course_vertex_colors(o)), &o});
}

void scene_course_draw::draw(float angle, Primitive type) {
  r_.set_view(course_view_matrix(scene_, tasks_));
  r_.set_projection(course_projection_matrix(scene_, tasks_));
  for (const loaded_object& o : objects_) {
    r_.set_model(course_model_matrix(*o.source, tasks_, angle));
    if (type == Primitive::Line)
      r_.draw(o.positions, o.indices, type);
    else
      r_.draw(o.positions, o.indices, o.colors, type);
  }
}

}  // namespace rst
