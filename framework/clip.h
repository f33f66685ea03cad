#pragma once

#include <Eigen/Core>
#include <vector>

namespace rst {

// A vertex in clip space (after model, view and projection, before the divide) with the
// attributes that travel with it. Every attribute is affine in clip space, so a vertex made
// where an edge crosses a plane interpolates them linearly with the same parameter.
struct clip_vertex {
  Eigen::Vector4f position;  // clip space: (x, y, z, w)
  Eigen::Vector3f color = Eigen::Vector3f::Zero();     // 0..255
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  Eigen::Vector2f tex_coords = Eigen::Vector2f::Zero();
  Eigen::Vector3f view_pos = Eigen::Vector3f::Zero();
};

clip_vertex lerp(const clip_vertex& a, const clip_vertex& b, float t);

// Signed distances to the near and far planes of the lecture's projection (docs/conventions.md):
// with n = -zNear the near plane maps to NDC z = +1 and the clip w is the view-space z (negative
// in front of the camera), so "in front of the near plane" is z - w >= 0 and "before the far
// plane" is -z - w >= 0. Points behind the camera (w > 0) are outside the near plane.
float near_distance(const Eigen::Vector4f& clip);
float far_distance(const Eigen::Vector4f& clip);

// Sutherland-Hodgman clipping of a convex polygon against the near and far planes, in
// homogeneous coordinates (before the divide, where a triangle crossing the camera plane is still
// one piece). Returns the visible part: empty, or a convex polygon of 3 to 5 vertices.
// x and y are not clipped here: the rasterizer's bounding box is clamped to the image.
std::vector<clip_vertex> clip_polygon(const std::vector<clip_vertex>& polygon);

}  // namespace rst
