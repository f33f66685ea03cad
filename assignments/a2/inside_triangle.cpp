#include "a2.h"

// A2T1: insideTriangle
//
// Returns whether the point (x, y) lies inside the triangle v[0], v[1], v[2] (screen space, only
// x and y are used). x and y are floats: the rasterizer asks at pixel centres (x + 0.5, y + 0.5),
// and for A2T3 at sub-pixel sample positions.
//
// Method (lecture 5): walk the edges in order, v0->v1, v1->v2, v2->v0. For each edge, the z
// component of cross(edge, point - edge start) says on which side of the edge the point lies.
// The point is inside when it is on the same side of all three edges. Eigen's cross() needs 3D
// vectors: use (x, y, 0), or write x1 * y2 - x2 * y1 yourself.
//
// Rules:
//   - both windings count: a clockwise triangle covers the same points as the counter-clockwise
//     one with the same vertices;
//   - a zero-area triangle (collinear or repeated vertices) contains no point;
//   - a point exactly on an edge: inside for a top or left edge, outside for a bottom or right
//     edge (the top-left rule, docs/students/conventions.md), so two triangles sharing an edge never both
//     cover a sample. Tests of the rule use points exactly on an edge, with coordinates that are
//     exact in float (like 2.5), so rounding never decides them; elsewhere the grader never takes
//     points for samples within 1e-3 pixel of an edge.
bool insideTriangle(float x, float y, const Eigen::Vector3f* v) {
  // TODO A2T1: the three edge tests.
  return false;
}
