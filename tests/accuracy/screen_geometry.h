#pragma once

#include <Eigen/Core>
#include <vector>

#include "scene.h"

// A scene's triangles in screen space, each with one colour: the input of the ground truth and of
// the accuracy report's own renderers (docs/students/accuracy.md). The same vertex stage as the scene
// pipeline's (camera_matrices.h, the near-plane clip, the divide and the viewport), in the same
// float arithmetic, so that both see the same triangles.
namespace kit_accuracy {

struct flat_triangle {
  Eigen::Vector2d v[3];   // pixels, +y up
  float depth[3];         // [0, 1], smaller is closer (viewport.h)
  Eigen::Vector3f color;  // RGB 0..255: the object's colour, or the mean of the vertex colours
};

std::vector<flat_triangle> screen_triangles(const rst::scene& s);

// A flat triangle's depth as the plane through its vertices (flat for a degenerate one, which
// covers nothing), evaluated at any screen point.
struct depth_plane {
  explicit depth_plane(const flat_triangle& t) : x0(t.v[0].x()), y0(t.v[0].y()), z0(t.depth[0]) {
    const Eigen::Vector2d e1 = t.v[1] - t.v[0], e2 = t.v[2] - t.v[0];
    const double det = e1.x() * e2.y() - e2.x() * e1.y();
    const double dz1 = t.depth[1] - t.depth[0], dz2 = t.depth[2] - t.depth[0];
    if (det != 0) dzdx = (dz1 * e2.y() - dz2 * e1.y()) / det, dzdy = (e1.x() * dz2 - e2.x() * dz1) / det;
  }
  float at(double x, double y) const { return float(z0 + dzdx * (x - x0) + dzdy * (y - y0)); }
  double x0, y0, z0, dzdx = 0, dzdy = 0;
};

}  // namespace kit_accuracy
