#pragma once

#include <cstddef>

// What one frame of the scene pipeline (effects_pipeline.h) allocated and did, to show that an
// effect the scene does not call for costs nothing.
namespace rst {

struct pipeline_counters {
  // Bytes allocated per buffer.
  size_t color_buffer_bytes = 0;   // the frame: one RGB float triple per pixel
  size_t depth_buffer_bytes = 0;   // depth_test: one float per sample
  size_t sample_buffer_bytes = 0;  // msaa > 1: one RGB float triple per sample
  size_t triangle_list_bytes = 0;  // painter: the screen triangles, kept to be sorted
  size_t buffer_bytes() const {
    return color_buffer_bytes + depth_buffer_bytes + sample_buffer_bytes + triangle_list_bytes;
  }

  size_t triangles_in = 0;              // the scene's triangles
  size_t triangles_after_clipping = 0;  // screen triangles drawn (clipping: 0, 1 or 2 per triangle)
  size_t samples_covered = 0;           // samples the coverage test found inside a triangle
  size_t depth_tests = 0;               // samples compared with the depth buffer
  size_t fragments_shaded = 0;          // colours computed (once per pixel and triangle; line pixels)
  // Fragments for which each attribute was interpolated, and the floats interpolated in all.
  size_t colors_interpolated = 0;
  size_t normals_interpolated = 0;
  size_t view_positions_interpolated = 0;
  size_t uvs_interpolated = 0;
  size_t attributes_interpolated() const {
    return 3 * (colors_interpolated + normals_interpolated + view_positions_interpolated) + 2 * uvs_interpolated;
  }
};

}  // namespace rst
