#pragma once

#include <Eigen/Core>

#include "scene.h"

// The matrices of a scene's camera, for the framework's own renderers (the assignment apps build
// theirs with the students' task functions, scene_course_draw.h). Conventions of
// docs/students/conventions.md: the camera looks down -z with +y up after the view transform; the
// projection is the lecture's M_ortho * M_persp->ortho with n = -near and f = -far, so clip w is
// the view-space z and the near plane maps to NDC z = +1.
namespace rst {

// World to view space: a rotation taking (right, up, -gaze) to the axes, after the translation
// by -eye. up is made perpendicular to the gaze (the loader checks they are not parallel).
Eigen::Matrix4f view_matrix(const camera& c);

// View to clip space for aspect ratio = width / height.
Eigen::Matrix4f projection_matrix(const camera& c, float aspect_ratio);

}  // namespace rst
