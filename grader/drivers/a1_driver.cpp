// The A1 driver: `a1_driver <input.json> <out-dir>` (driver_io.h). Input kinds "call" and
// "scene" (a wireframe; scene_input.h).
#include "a1.h"
#include "driver_io.h"
#include "scene_input.h"

namespace {

using driver::json;

json call(const std::string& f, const json& a) {
  using driver::number;
  using driver::vec;
  if (f == "get_model_matrix") return driver::matrix(get_model_matrix(number(a.at(0))));
  if (f == "get_projection_matrix")
    return driver::matrix(get_projection_matrix(number(a.at(0)), number(a.at(1)), number(a.at(2)), number(a.at(3))));
  if (f == "project_to_ndc") {
    const std::vector<Eigen::Vector3f> points = driver::points3(a.at(4));
    const Eigen::Matrix4f p = get_projection_matrix(number(a.at(0)), number(a.at(1)), number(a.at(2)), number(a.at(3)));
    json out = json::array();
    for (const Eigen::Vector3f& x : points) {
      const Eigen::Vector4f clip = p * Eigen::Vector4f(x.x(), x.y(), x.z(), 1.0f);
      out.push_back(driver::vector(Eigen::Vector3f(clip.head<3>() / clip.w())));
    }
    return out;
  }
  if (f == "get_rotation") return driver::matrix(get_rotation(vec<3>(a.at(0)), number(a.at(1))));
  if (f == "get_view_matrix") return driver::matrix(get_view_matrix(vec<3>(a.at(0)), vec<3>(a.at(1)), vec<3>(a.at(2))));
  throw driver::input_error("a1 has no function \"" + f + "\"");
}

}  // namespace

int main(int argc, char** argv) {
  return driver::main(argc, argv, [](const json& input, const std::filesystem::path& out) {
    const std::string kind = input.at("kind").get<std::string>();
    if (kind == "call") return driver::run_calls(input, call);
    if (kind == "scene") return driver::draw_scene(input, out);
    if (kind == "build") return json{{"kind", "build"}};
    throw driver::input_error("a1 tests have input kind \"call\" or \"scene\", not \"" + kind + "\"");
  });
}
