#pragma once

#include "mesh.h"

// Procedural meshes with normals (of length 1, outwards on closed meshes) and uvs in [0, 1]. Each
// is centred on the origin; the parameter defaults are the scene format's (docs/students/scenes.md).
namespace rst {

// In the xz plane (y = 0), facing +y; u runs along +x, v along -z.
struct plane_params {
  float width = 1;  // along x
  float depth = 1;  // along z
};
// A plane cut into columns x rows quads: (columns+1)(rows+1) vertices, 2 columns rows triangles.
struct grid_params {
  float width = 1;
  float depth = 1;
  int columns = 8;
  int rows = 8;
};
// Axis-aligned, 4 vertices per face (flat normals): 24 vertices, 12 triangles.
struct cube_params {
  float size = 1;  // edge length
};
// (segments+1)(rings+1) vertices (the seam and the poles repeated for their uvs),
// 2 segments (rings-1) triangles; the poles on the y axis.
struct uv_sphere_params {
  float radius = 1;
  int segments = 32;  // around the y axis, >= 3
  int rings = 16;     // from pole to pole, >= 2
};
// Around the y axis: (segments+1)(sides+1) vertices, 2 segments sides triangles.
struct torus_params {
  float major_radius = 1;     // centre of the tube to the y axis
  float minor_radius = 0.25f; // radius of the tube
  int segments = 32;          // around the y axis, >= 3
  int sides = 16;             // around the tube, >= 3
};

mesh make_plane(const plane_params& p);
mesh make_grid(const grid_params& p);
mesh make_cube(const cube_params& p);
mesh make_uv_sphere(const uv_sphere_params& p);
mesh make_torus(const torus_params& p);

}  // namespace rst
