// The A0 driver: `a0_driver <input.json> <out-dir>` (driver_io.h). Input kind "call" only.
#include "a0.h"
#include "driver_io.h"

namespace {

using driver::json;

json call(const std::string& f, const json& a) {
  using driver::number;
  using driver::vec;
  if (f == "rotate_then_translate")
    return driver::vector(rotate_then_translate(vec<3>(a.at(0)), number(a.at(1)), number(a.at(2)), number(a.at(3))));
  if (f == "dot_product") return driver::value(dot_product(vec<3>(a.at(0)), vec<3>(a.at(1))));
  if (f == "angle_between") return driver::value(angle_between(vec<3>(a.at(0)), vec<3>(a.at(1))));
  if (f == "project_onto") return driver::vector(project_onto(vec<3>(a.at(0)), vec<3>(a.at(1))));
  if (f == "cross_product") return driver::vector(cross_product(vec<3>(a.at(0)), vec<3>(a.at(1))));
  if (f == "point_in_triangle")
    return point_in_triangle(vec<2>(a.at(0)), vec<2>(a.at(1)), vec<2>(a.at(2)), vec<2>(a.at(3)));
  if (f == "scale_2d") return driver::matrix(scale_2d(number(a.at(0)), number(a.at(1))));
  if (f == "reflect_about_x_axis_2d") return driver::matrix(reflect_about_x_axis_2d());
  if (f == "reflect_about_y_axis_2d") return driver::matrix(reflect_about_y_axis_2d());
  if (f == "shear_x_2d") return driver::matrix(shear_x_2d(number(a.at(0))));
  if (f == "rotate_2d") return driver::matrix(rotate_2d(number(a.at(0))));
  if (f == "translate_2d") return driver::matrix(translate_2d(number(a.at(0)), number(a.at(1))));
  if (f == "rotate_about_2d") return driver::matrix(rotate_about_2d(vec<2>(a.at(0)), number(a.at(1))));
  if (f == "convolve_1d") return driver::vector(convolve_1d(driver::numbers(a.at(0)), driver::numbers(a.at(1))));
  if (f == "box_filter_3x3")
    return driver::vector(box_filter_3x3(driver::numbers(a.at(0)), driver::integer(a.at(1)), driver::integer(a.at(2))));
  throw driver::input_error("a0 has no function \"" + f + "\"");
}

}  // namespace

int main(int argc, char** argv) {
  return driver::main(argc, argv, [](const json& input, const std::filesystem::path&) {
    const std::string kind = input.at("kind").get<std::string>();
    if (kind == "call") return driver::run_calls(input, call);
    if (kind == "build") return json{{"kind", "build"}};
    throw driver::input_error("a0 tests have input kind \"call\", not \"" + kind + "\"");
  });
}
