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

// Signed distance to the near plane of the lecture's projection (docs/students/conventions.md): with
// n = -zNear the near plane maps to NDC z = +1 and the clip w is the view-space z (negative in
// front of the camera), so "in front of the near plane" is z - w >= 0. Points behind the camera
// (w > 0) are outside.
float near_distance(const Eigen::Vector4f& clip);

// Sutherland-Hodgman clipping of a convex polygon against the near plane, in homogeneous
// coordinates (before the divide, where a triangle crossing the camera plane is still one piece).
// Returns the visible part: empty, or a convex polygon of 3 or 4 vertices.
// Only the near plane is clipped: it is the one whose absence breaks the picture (the divide by a
// w of the wrong sign). x and y are handled by the rasterizer's bounding box, clamped to the
// image; geometry beyond the far plane keeps a depth > 1 and is drawn, so that the classic
// "positive n and f" projection shows its classic symptom (the image turned by 180 degrees)
// instead of vanishing.
std::vector<clip_vertex> clip_polygon(const std::vector<clip_vertex>& polygon);

}  // namespace rst
