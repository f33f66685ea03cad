// The A3 driver: `a3_driver <input.json> <out-dir>` (driver_io.h). Input kinds:
//   "call"              one fragment payload per call, given as data, through the named shader
//                       (A3T2-A3T5), or a bilinear lookup (A3T6) in a generated texture
//                       (a3_textures.h); a shader's colour is clamped to 0..255 as the frame
//                       buffer shows it. For the grader's mistake models only: "shader_mistake"
//                       (the shader's arguments, then its name and the mistake's) runs
//                       a3_shading_mistakes.h on the same payload, "bilinear_mistake" (the
//                       lookup's arguments, then the mistake's name) a3_texture_mistakes.h.
//   "shaded_triangles"  screen-space triangles with per-vertex w, colours, normals and texture
//                       coordinates filled by A3T1, each pixel coloured by one interpolated
//                       attribute: "color" (RGB), "tex_coords" (u, v) * 255 in red and green, or
//                       "normal" (normal_fragment_shader, which normalises it again), or
//                       "normal_raw" (the normal as it arrives, (n + 1) / 2 * 255, so that an
//                       interpolated normal left shorter than 1 shows). The attributes are what A3T1 is
//                       tested on; the shaders have tests of their own.
#include <algorithm>
#include <cmath>

#include "a3.h"
#include "a3_shading_mistakes.h"
#include "a3_texture_mistakes.h"
#include "a3_textures.h"
#include "driver_io.h"

namespace {

using driver::json;

// A shader's colour as a pixel holds it (NaN is kept: the grader reports it).
json pixel(const Eigen::Vector3f& c) {
  json out = json::array();
  for (int k = 0; k < 3; ++k)
    out.push_back(std::isnan(c[k]) ? json(nullptr) : json(double(std::clamp(c[k], 0.0f, 255.0f))));
  return out;
}

fragment_shader_payload payload(const json& view_pos, const json& color, const json& normal) {
  fragment_shader_payload p;
  p.view_pos = driver::vec<3>(view_pos);
  p.color = driver::vec<3>(color);
  p.normal = driver::vec<3>(normal);
  return p;
}

// The texture shaders' payloads: colour (unused by them) grey, the texture named.
fragment_shader_payload textured(const json& view_pos, const json* color, const json& normal, const json& uv,
                                 const json& texture) {
  fragment_shader_payload p = payload(view_pos, color ? *color : json::array({0.5, 0.5, 0.5}), normal);
  p.tex_coords = driver::vec<2>(uv);
  p.texture = &driver::generated_texture(texture.get<std::string>());
  return p;
}

// A shader's payload from its call's arguments (phong: view_pos, color, normal; texture and bump:
// view_pos, normal, uv, texture; displacement: view_pos, color, normal, uv, texture).
fragment_shader_payload shader_payload(const std::string& f, const json& a) {
  if (f == "phong_fragment_shader") return payload(a.at(0), a.at(1), a.at(2));
  if (f == "texture_fragment_shader" || f == "bump_fragment_shader")
    return textured(a.at(0), nullptr, a.at(1), a.at(2), a.at(3));
  if (f == "displacement_fragment_shader") return textured(a.at(0), &a.at(1), a.at(2), a.at(3), a.at(4));
  throw driver::input_error("a3 has no shader \"" + f + "\"");
}

json call(const std::string& f, const json& a) {
  if (f == "phong_fragment_shader") return pixel(phong_fragment_shader(shader_payload(f, a)));
  if (f == "shader_mistake") {
    // The shader's own arguments, then the shader's name and the mistake's.
    const size_t n = a.size();
    if (n < 2) throw driver::input_error("shader_mistake takes the shader's arguments, its name and a mistake");
    const std::string shader = a.at(n - 2).get<std::string>();
    json args = a;
    args.erase(args.end() - 2, args.end());
    return pixel(driver::shader_with_mistake(shader, shader_payload(shader, args), a.at(n - 1).get<std::string>()));
  }
  if (f == "bilinear_mistake") {
    const Texture& t = driver::generated_texture(a.at(0).get<std::string>());
    return driver::vector(
        driver::bilinear_mistake(t, driver::number(a.at(1)), driver::number(a.at(2)), a.at(3).get<std::string>()));
  }
  if (f == "texture_fragment_shader") return pixel(texture_fragment_shader(shader_payload(f, a)));
  if (f == "bump_fragment_shader") return pixel(bump_fragment_shader(shader_payload(f, a)));
  if (f == "displacement_fragment_shader") return pixel(displacement_fragment_shader(shader_payload(f, a)));
  if (f == "getColorBilinear") {
    const Texture& t = driver::generated_texture(a.at(0).get<std::string>());
    return driver::vector(t.getColorBilinear(driver::number(a.at(1)), driver::number(a.at(2))));
  }
  throw driver::input_error("a3 has no function \"" + f + "\"");
}

fragment_shader_function attribute_shader(const std::string& name) {
  if (name == "color") return [](const fragment_shader_payload& p) -> Eigen::Vector3f { return p.color * 255.0f; };
  if (name == "tex_coords")
    return [](const fragment_shader_payload& p) -> Eigen::Vector3f {
      return Eigen::Vector3f(p.tex_coords.x(), p.tex_coords.y(), 0) * 255.0f;
    };
  if (name == "normal") return normal_fragment_shader;
  if (name == "normal_raw")
    return [](const fragment_shader_payload& p) -> Eigen::Vector3f {
      return (p.normal + Eigen::Vector3f(1, 1, 1)) / 2.0f * 255.0f;
    };
  throw driver::input_error("no attribute shader \"" + name + "\"");
}

json draw_shaded_triangles(const json& input, const std::filesystem::path& out) {
  std::vector<Triangle> triangles;
  for (const json& t : input.at("triangles")) {
    const driver::triangle3 v = driver::triangle(t.at("v"));
    const Eigen::Vector3f w = driver::vec<3>(t.at("w"));
    Triangle tri;
    for (int k = 0; k < 3; ++k) {
      tri.setVertex(k, v.v[k]);
      tri.setW(k, w[k]);
      const Eigen::Vector3f c = driver::vec<3>(t.at("colors").at(k));
      tri.setColor(k, c.x(), c.y(), c.z());
      tri.setNormal(k, driver::vec<3>(t.at("normals").at(k)));
      const Eigen::Vector2f uv = driver::vec<2>(t.at("tex_coords").at(k));
      tri.setTexCoord(k, uv.x(), uv.y());
    }
    triangles.push_back(tri);
  }
  rst::rasterizer r(driver::integer(input.at("width")), driver::integer(input.at("height")));
  r.set_fragment_shader(attribute_shader(input.at("shader").get<std::string>()));
  json output{{"kind", "image"}, {"samples", 1}};
  const json drawn = driver::guarded([&] {
    r.draw_shaded_screen_triangles(triangles);
    return json();
  });
  if (drawn.contains("threw")) output["threw"] = drawn["threw"];
  driver::write_images(r, out, output);
  return output;
}

}  // namespace

int main(int argc, char** argv) {
  return driver::main(argc, argv, [](const json& input, const std::filesystem::path& out) {
    const std::string kind = input.at("kind").get<std::string>();
    if (kind == "call") return driver::run_calls(input, call);
    if (kind == "shaded_triangles") return draw_shaded_triangles(input, out);
    if (kind == "build") return json{{"kind", "build"}};
    throw driver::input_error("a3 tests have input kind \"call\" or \"shaded_triangles\", not \"" + kind + "\"");
  });
}
