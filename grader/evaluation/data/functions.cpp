#include "evaluation/data/functions.h"

namespace grader {

namespace {

using a = arg_kind;
using r = result_kind;

// The table all_functions gives; nothing reads it during static initialisation.
const std::vector<function_info> kFunctions{
    // A0
    {"a0",
     "rotate_then_translate",
     "A0T1",
     {a::vec3, a::number, a::number, a::number},
     r::vec3,
     1,
     "rotate_then_translate(p, angle, tx, ty)"},
    {"a0", "dot_product", "A0T2", {a::vec3, a::vec3}, r::number, -1, "dot_product(a, b)"},
    {"a0", "angle_between", "A0T2", {a::vec3, a::vec3}, r::number, -1, "angle_between(a, b)"},
    {"a0", "project_onto", "A0T2", {a::vec3, a::vec3}, r::vec3, -1, "project_onto(b, a)"},
    {"a0", "cross_product", "A0T2", {a::vec3, a::vec3}, r::vec3, -1, "cross_product(a, b)"},
    {"a0",
     "point_in_triangle",
     "A0T3",
     {a::vec2, a::vec2, a::vec2, a::vec2},
     r::boolean,
     -1,
     "point_in_triangle(p, a, b, c)"},
    {"a0", "scale_2d", "A0T4", {a::number, a::number}, r::matrix3, -1, "scale_2d(sx, sy)"},
    {"a0", "reflect_about_x_axis_2d", "A0T4", {}, r::matrix3, -1, "reflect_about_x_axis_2d()"},
    {"a0", "reflect_about_y_axis_2d", "A0T4", {}, r::matrix3, -1, "reflect_about_y_axis_2d()"},
    {"a0", "shear_x_2d", "A0T4", {a::number}, r::matrix3, -1, "shear_x_2d(a)"},
    {"a0", "rotate_2d", "A0T4", {a::number}, r::matrix3, 0, "rotate_2d(angle)"},
    {"a0", "translate_2d", "A0T5", {a::number, a::number}, r::matrix3, -1, "translate_2d(tx, ty)"},
    {"a0", "rotate_about_2d", "A0T5", {a::vec2, a::number}, r::matrix3, 1, "rotate_about_2d(c, angle)"},
    {"a0", "convolve_1d", "A0T6", {a::numbers, a::numbers}, r::numbers, -1, "convolve_1d(signal, kernel)"},
    {"a0",
     "box_filter_3x3",
     "A0T7",
     {a::numbers, a::integer, a::integer},
     r::numbers,
     -1,
     "box_filter_3x3(image, width, height)"},
    // A1
    {"a1", "get_model_matrix", "A1T1", {a::number}, r::matrix4, 0, "get_model_matrix(rotation_angle)"},
    {"a1",
     "get_projection_matrix",
     "A1T2",
     {a::number, a::number, a::number, a::number},
     r::matrix4,
     -1,
     "get_projection_matrix(eye_fov, aspect_ratio, zNear, zFar)"},
    // The driver calls get_projection_matrix and divides P * (x, y, z, 1) by its w, per point.
    {"a1",
     "project_to_ndc",
     "A1T2",
     {a::number, a::number, a::number, a::number, a::points3},
     r::points3,
     -1,
     "get_projection_matrix(eye_fov, aspect_ratio, zNear, zFar) applied to points, divided by w"},
    {"a1", "get_rotation", "A1T3", {a::vec3, a::number}, r::matrix4, 1, "get_rotation(axis, angle)"},
    {"a1", "get_view_matrix", "A1T4", {a::vec3, a::vec3, a::vec3}, r::matrix4, -1, "get_view_matrix(eye, gaze, up)"},
    // A2
    {"a2", "insideTriangle", "A2T1", {a::number, a::number, a::triangle}, r::boolean, -1, "insideTriangle(x, y, v)"},
    // The driver calls insideTriangle(x, y, t.v) for each triangle and counts the trues.
    {"a2",
     "count_inside",
     "A2T1",
     {a::number, a::number, a::triangles},
     r::integer,
     -1,
     "the number of triangles for which insideTriangle(x, y, v) is true"},
    // A3: each call is one fragment's payload; the driver returns the shader's colour clamped
    // to 0..255, as the frame buffer stores it.
    {"a3",
     "phong_fragment_shader",
     "A3T2",
     {a::vec3, a::vec3, a::vec3},
     r::vec3,
     -1,
     "phong_fragment_shader(payload) with view_pos, color, normal"},
    {"a3",
     "texture_fragment_shader",
     "A3T3",
     {a::vec3, a::vec3, a::vec2, a::texture},
     r::vec3,
     -1,
     "texture_fragment_shader(payload) with view_pos, normal, tex_coords, texture"},
    {"a3",
     "bump_fragment_shader",
     "A3T4",
     {a::vec3, a::vec3, a::vec2, a::texture},
     r::vec3,
     -1,
     "bump_fragment_shader(payload) with view_pos, normal, tex_coords, texture (the height map)"},
    {"a3",
     "displacement_fragment_shader",
     "A3T5",
     {a::vec3, a::vec3, a::vec3, a::vec2, a::texture},
     r::vec3,
     -1,
     "displacement_fragment_shader(payload) with view_pos, color, normal, tex_coords, texture (the height map)"},
    {"a3",
     "getColorBilinear",
     "A3T6",
     {a::texture, a::number, a::number},
     r::vec3,
     -1,
     "texture.getColorBilinear(u, v)"},
};

}  // namespace

const std::vector<function_info>& all_functions() { return kFunctions; }

const function_info* find_function(const std::string& assignment, const std::string& name) {
  for (const function_info& f : all_functions())
    if (f.assignment == assignment && f.name == name) return &f;
  return nullptr;
}

std::string to_string(arg_kind k) {
  switch (k) {
    case arg_kind::number:
      return "a number";
    case arg_kind::integer:
      return "an integer";
    case arg_kind::vec2:
      return "[x, y]";
    case arg_kind::vec3:
      return "[x, y, z]";
    case arg_kind::triangle:
      return "a triangle [[x, y, z], [x, y, z], [x, y, z]]";
    case arg_kind::triangles:
      return "a list of triangles [[[x, y, z], [x, y, z], [x, y, z]], ...]";
    case arg_kind::numbers:
      return "a list of numbers";
    case arg_kind::points3:
      return "a list of points [[x, y, z], ...]";
    case arg_kind::texture:
      return "the name of a generated texture (\"checker\", \"height\")";
  }
  return "?";
}

}  // namespace grader
