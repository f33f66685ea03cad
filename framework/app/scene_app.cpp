#include "scene_app.h"

#include <cstdio>

#include "image_io.h"
#include "scene_loader.h"
#include "scene_warnings.h"

namespace rst {

int run_scene_app(const std::string& name, const app_options& options, const course_tasks& tasks,
                  const std::function<Primitive(rasterizer& r, const scene& s)>& set_up) {
  scene s;
  try {
    s = load_scene(options.scene_file);
  } catch (const scene_error& e) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
    return 1;
  }
  rasterizer r(s.width, s.height);
  const Primitive type = set_up(r, s);
  // What the app does not draw of what the scene calls for, then the scene's warnings and notes
  // for what the app does draw.
  scene drawn = s;
  drawn.effects = course_drawn_effects(r, type);
  for (const std::string& ignored : ignored_effects(s.effects, drawn.effects))
    std::fprintf(stderr, "%s: ignores %s\n", name.c_str(), ignored.c_str());
  for (const scene_message& m : check_scene(drawn, s.effects)) std::fprintf(stderr, "%s: %s\n", name.c_str(), to_string(m).c_str());
  scene_course_draw drawing(r, s, tasks);
  return run_app(name, options, [&](float angle) {
    r.clear(Buffers::Color | Buffers::Depth);
    drawing.draw(angle, type);
    explain_empty_frame(r);
    return to_image(r.frame_buffer(), s.width, s.height);
  });
}

}  // namespace rst
