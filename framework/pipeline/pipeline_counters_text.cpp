#include "pipeline_counters_text.h"

namespace rst {

std::string counters_text(const pipeline_counters& c) {
  std::string out;
  auto line = [&](const char* name, size_t value) { out += std::string(name) + ": " + std::to_string(value) + "\n"; };
  line("color_buffer_bytes", c.color_buffer_bytes);
  line("depth_buffer_bytes", c.depth_buffer_bytes);
  line("sample_buffer_bytes", c.sample_buffer_bytes);
  line("triangle_list_bytes", c.triangle_list_bytes);
  line("triangles_in", c.triangles_in);
  line("triangles_after_clipping", c.triangles_after_clipping);
  line("samples_covered", c.samples_covered);
  line("depth_tests", c.depth_tests);
  line("fragments_shaded", c.fragments_shaded);
  line("colors_interpolated", c.colors_interpolated);
  line("normals_interpolated", c.normals_interpolated);
  line("view_positions_interpolated", c.view_positions_interpolated);
  line("uvs_interpolated", c.uvs_interpolated);
  line("attributes_interpolated", c.attributes_interpolated());
  return out;
}

}  // namespace rst
