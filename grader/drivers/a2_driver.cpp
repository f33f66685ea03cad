// The A2 driver: `a2_driver <input.json> <out-dir>` (driver_io.h). Input kinds "call"
// (insideTriangle), "screen_triangles" and "scene" (scene_input.h).
#include "a2.h"
#include "driver_io.h"
#include "scene_input.h"

namespace {

using driver::json;

json call(const std::string& f, const json& a) {
  if (f == "insideTriangle") {
    const driver::triangle3 t = driver::triangle(a.at(2));
    return insideTriangle(driver::number(a.at(0)), driver::number(a.at(1)), t.v);
  }
  if (f == "count_inside") {
    const float x = driver::number(a.at(0)), y = driver::number(a.at(1));
    std::vector<driver::triangle3> triangles;
    for (const json& t : a.at(2)) triangles.push_back(driver::triangle(t));
    int count = 0;
    for (const driver::triangle3& t : triangles) count += insideTriangle(x, y, t.v) ? 1 : 0;
    return count;
  }
  throw driver::input_error("a2 has no function \"" + f + "\"");
}

}  // namespace

int main(int argc, char** argv) {
  return driver::main(argc, argv, [](const json& input, const std::filesystem::path& out) {
    const std::string kind = input.at("kind").get<std::string>();
    if (kind == "call") return driver::run_calls(input, call);
    if (kind == "screen_triangles") return driver::draw_screen_triangles(input, out);
    if (kind == "scene") return driver::draw_scene(input, out);
    if (kind == "build") return json{{"kind", "build"}};
    throw driver::input_error("a2 tests have input kind \"call\", \"screen_triangles\" or \"scene\", not \"" + kind +
                              "\"");
  });
}
