#include "quality_settings.h"

#include <memory>

#include "effects_pipeline.h"
#include "ground_truth.h"
#include "point_sampling.h"
#include "post_filters.h"

namespace kit_accuracy {

namespace {

// The scene at `scale` times its size with `msaa` samples per pixel, through the pipeline.
std::function<frame()> pipeline_render(const rst::scene& s, int scale, int msaa, rst::shading shading,
                                       rst::texture_filter filter) {
  rst::scene changed = s;
  changed.width *= scale;
  changed.height *= scale;
  changed.effects.msaa = msaa;
  changed.effects.shading = shading;
  changed.effects.texture = filter;
  auto renderer = std::make_shared<rst::scene_renderer>(changed);
  return [renderer] { return renderer->render().frame_buffer; };
}

}  // namespace

std::vector<quality_setting> quality_settings(const rst::scene& s, const std::vector<flat_triangle>& triangles,
                                              bool overlapping) {
  const int w = s.width, h = s.height;
  std::vector<quality_setting> settings;
  for (int n : rst::msaa_values()) settings.push_back({"MSAA, standard positions", std::to_string(n), pipeline_render(s, 1, n, s.effects.shading, s.effects.texture)});
  for (int k : {2, 3, 4, 8}) {
    auto large = pipeline_render(s, k, 1, s.effects.shading, s.effects.texture);
    settings.push_back({"SSAA k x k grid, box filter (blur, then sample)", std::to_string(k) + "x" + std::to_string(k),
                        [large, w, h, k] { return box_downsample(large(), w, h, k); }});
  }
  auto one = pipeline_render(s, 1, 1, s.effects.shading, s.effects.texture);
  settings.push_back({"sample, then blur (3 x 3 box)", "1 + blur", [one, w, h] { return box_blur(one(), w, h); }});
  settings.push_back({"edge blend filter (FXAA-like)", "1 + filter", [one, w, h] { return edge_blend_filter(one(), w, h); }});
  if (s.effects.lighting != rst::lighting::none) {
    for (rst::shading shading : {rst::shading::flat, rst::shading::gouraud, rst::shading::phong})
      settings.push_back({"shading frequency, one sample", rst::shading_names()[size_t(shading)],
                          pipeline_render(s, 1, 1, shading, s.effects.texture)});
    return settings;
  }
  if (s.effects.texture != rst::texture_filter::none) {
    for (rst::texture_filter filter :
         {rst::texture_filter::nearest, rst::texture_filter::bilinear, rst::texture_filter::trilinear})
      settings.push_back({"texture filter, one sample", rst::texture_filter_names()[size_t(filter)],
                          pipeline_render(s, 1, 1, s.effects.shading, filter)});
    return settings;
  }
  if (!overlapping)
    settings.push_back({"exact area", "area", [&triangles, w, h] { return exact_area_image(triangles, w, h); }});
  auto fixed = std::make_shared<std::vector<int>>(fixed_point_coverage_counts(triangles, w, h));
  for (arithmetic a : {arithmetic::fixed_point, arithmetic::double_precision, arithmetic::single_precision}) {
    quality_setting q{"arithmetic, one sample", arithmetic_name(a),
                      [&triangles, w, h, a] { return render_point_sampled(triangles, w, h, a).image; }};
    q.coverage_faults = [&triangles, w, h, a, fixed] {
      return long(render_point_sampled(triangles, w, h, a, *fixed).coverage_faults);
    };
    settings.push_back(std::move(q));
  }
  return settings;
}

}  // namespace kit_accuracy
