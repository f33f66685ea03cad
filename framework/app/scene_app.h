#pragma once

#include <functional>
#include <string>

#include "app.h"
#include "scene.h"
#include "scene_course_draw.h"

namespace rst {

// An app's --scene mode: loads options.scene_file (an error in it is printed and ends the app
// with status 1), makes a rasterizer of the scene's size, lets set_up(r, scene) configure it for
// the scene's effects and choose the primitive, then renders as run_app does with
// scene_course_draw.
int run_scene_app(const std::string& name, const app_options& options, const course_tasks& tasks,
                  const std::function<Primitive(rasterizer& r, const scene& s)>& set_up);

}  // namespace rst
