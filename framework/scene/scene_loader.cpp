#include "scene_loader.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "obj_mesh.h"
#include "procedural_mesh.h"

namespace rst {
namespace {

using json = nlohmann::json;

// A field of the scene file: its value and its JSON path, for messages.
class field {
 public:
  field(const std::string& file, const json& value, std::string path) : file_(file), value_(value), path_(std::move(path)) {}

  const json& value() const { return value_; }
  const std::string& path() const { return path_; }

  [[noreturn]] void fail(const std::string& what) const {
    throw scene_error(fmt::format("{}: {}: {}", file_, path_.empty() ? "(top level)" : path_, what));
  }
  [[noreturn]] void expected(const std::string& what) const {
    std::string got = value_.dump();
    if (got.size() > 40) got = got.substr(0, 37) + "...";
    fail(fmt::format("expected {}, got {}", what, got));
  }

  // An object whose keys are all among `known` (an unknown key is an error listing them).
  void require_object(const std::vector<std::string>& known) const {
    if (!value_.is_object()) expected("an object");
    for (const auto& item : value_.items()) {
      if (std::find(known.begin(), known.end(), item.key()) == known.end())
        child(item.key()).fail(fmt::format("unknown key; known keys here: {}", fmt::join(known, ", ")));
    }
  }
  bool has(const std::string& key) const { return value_.contains(key); }
  std::string child_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  field child(const std::string& key) const { return field(file_, value_.at(key), child_path(key)); }
  field required(const std::string& key, const std::string& what) const {
    if (!has(key)) throw scene_error(fmt::format("{}: {}: missing; expected {}", file_, child_path(key), what));
    return child(key);
  }
  field element(size_t i) const { return field(file_, value_.at(i), fmt::format("{}[{}]", path_, i)); }

  std::vector<field> array(const std::string& what) const {
    if (!value_.is_array()) expected(fmt::format("an array of {}", what));
    std::vector<field> elements;
    for (size_t i = 0; i < value_.size(); ++i) elements.push_back(element(i));
    return elements;
  }
  float number() const {
    if (!value_.is_number()) expected("a number");
    const double d = value_.get<double>();
    if (!std::isfinite(d) || std::abs(d) > 3.4e38) expected("a finite number (within the range of a float)");
    return static_cast<float>(d);
  }
  float positive_number() const {
    const float x = number();
    if (!(x > 0)) expected("a number > 0");
    return x;
  }
  int integer(int at_least) const {
    if (!value_.is_number_integer()) expected(fmt::format("an integer >= {}", at_least));
    const auto i = value_.get<long long>();
    if (i < at_least || i > 1000000) expected(fmt::format("an integer from {} to 1000000", at_least));
    return static_cast<int>(i);
  }
  bool boolean() const {
    if (!value_.is_boolean()) expected("true or false");
    return value_.get<bool>();
  }
  std::string string() const {
    if (!value_.is_string()) expected("a string");
    return value_.get<std::string>();
  }
  template <int n>
  Eigen::Matrix<float, n, 1> vector() const {
    if (!value_.is_array() || value_.size() != n) expected(fmt::format("an array of {} numbers", n));
    Eigen::Matrix<float, n, 1> v;
    for (int i = 0; i < n; ++i) v[i] = element(i).number();
    return v;
  }
  Eigen::Vector3f color() const {
    const Eigen::Vector3f c = vector<3>();
    if ((c.array() < 0).any() || (c.array() > 255).any()) expected("an RGB colour, three numbers in 0..255");
    return c;
  }
  // One of `names`; returns its index.
  int one_of(const std::vector<std::string>& names) const {
    const std::string what = fmt::format("one of {}", fmt::join(names, ", "));
    if (!value_.is_string()) expected(what);
    const auto it = std::find(names.begin(), names.end(), value_.get<std::string>());
    if (it == names.end()) expected(what);
    return static_cast<int>(it - names.begin());
  }
  // A file that must exist, relative to the scene file's folder.
  std::string existing_file(const std::string& kind) const {
    const std::filesystem::path relative = string();
    const std::filesystem::path resolved =
        relative.is_absolute() ? relative : std::filesystem::path(file_).parent_path() / relative;
    if (!std::filesystem::is_regular_file(resolved)) fail(fmt::format("the {} file {} does not exist", kind, resolved.string()));
    return resolved.string();
  }

 private:
  const std::string& file_;
  const json& value_;
  std::string path_;
};

template <int n>
std::vector<Eigen::Matrix<float, n, 1>> read_vectors(const field& f) {
  std::vector<Eigen::Matrix<float, n, 1>> result;
  for (const field& e : f.array(fmt::format("[{} numbers]", n))) result.push_back(e.vector<n>());
  return result;
}

camera read_camera(const field& f) {
  f.require_object({"eye", "target", "up", "fov_y_degrees", "near", "far"});
  camera c;
  if (f.has("eye")) c.eye = f.child("eye").vector<3>();
  if (f.has("target")) c.target = f.child("target").vector<3>();
  if (f.has("up")) c.up = f.child("up").vector<3>();
  if (f.has("fov_y_degrees")) {
    c.fov_y_degrees = f.child("fov_y_degrees").number();
    if (!(c.fov_y_degrees > 0 && c.fov_y_degrees < 180)) f.child("fov_y_degrees").expected("degrees between 0 and 180");
  }
  if (f.has("near")) c.near = f.child("near").positive_number();
  if (f.has("far")) c.far = f.child("far").positive_number();
  if (!(c.far > c.near)) f.fail(fmt::format("expected far > near (positive distances), got near {} and far {}", c.near, c.far));
  if ((c.target - c.eye).norm() == 0) f.fail("expected a target different from the eye");
  if (c.up.norm() == 0 || c.up.cross(c.target - c.eye).norm() == 0)
    f.child(f.has("up") ? "up" : "target").fail("expected an up direction not parallel to target - eye");
  return c;
}

transform read_transform(const field& f) {
  f.require_object({"translate", "rotate", "scale"});
  transform t;
  if (f.has("translate")) t.translate = f.child("translate").vector<3>();
  if (f.has("rotate")) {
    const field r = f.child("rotate");
    r.require_object({"axis", "degrees"});
    t.rotate_axis = r.required("axis", "the rotation axis, 3 numbers").vector<3>();
    t.rotate_degrees = r.required("degrees", "the angle in degrees").number();
    if (t.rotate_axis.norm() == 0) r.child("axis").expected("a non-zero axis");
  }
  if (f.has("scale")) {
    const field s = f.child("scale");
    t.scale = s.value().is_number() ? Eigen::Vector3f::Constant(s.number()) : s.vector<3>();
  }
  return t;
}

material read_material(const field& f) {
  f.require_object({"ka", "kd", "ks", "shininess"});
  material m;
  if (f.has("ka")) m.ka = f.child("ka").vector<3>();
  if (f.has("kd")) m.kd = f.child("kd").vector<3>();
  if (f.has("ks")) m.ks = f.child("ks").vector<3>();
  if (f.has("shininess")) m.shininess = f.child("shininess").positive_number();
  return m;
}

mesh read_triangles(const field& f) {
  f.require_object({"positions", "indices", "colors", "normals", "uvs"});
  mesh m;
  m.positions = read_vectors<3>(f.required("positions", "an array of [x, y, z]"));
  if (f.has("indices")) {
    for (const field& e : f.child("indices").array("[i, j, k] vertex indices")) {
      if (!e.value().is_array() || e.value().size() != 3) e.expected("3 vertex indices");
      Eigen::Vector3i t;
      for (int i = 0; i < 3; ++i) {
        const field index = e.element(i);
        t[i] = index.integer(0);
        if (t[i] >= static_cast<int>(m.positions.size()))
          index.expected(fmt::format("a vertex index below {} (the number of positions)", m.positions.size()));
      }
      m.indices.push_back(t);
    }
  } else {
    if (m.positions.size() % 3 != 0)
      f.child("positions").expected("3 positions per triangle (or give indices)");
    for (int i = 0; i < static_cast<int>(m.positions.size()); i += 3) m.indices.emplace_back(i, i + 1, i + 2);
  }
  const auto per_vertex = [&](const char* key, auto& out, auto read) {
    if (!f.has(key)) return;
    out = read(f.child(key));
    if (out.size() != m.positions.size())
      f.child(key).expected(fmt::format("one entry per position ({})", m.positions.size()));
  };
  per_vertex("colors", m.colors, [](const field& c) {
    std::vector<Eigen::Vector3f> colors;
    for (const field& e : c.array("RGB colours")) colors.push_back(e.color());
    return colors;
  });
  per_vertex("normals", m.normals, [](const field& n) {
    auto normals = read_vectors<3>(n);
    for (auto& v : normals) v.normalize();
    return normals;
  });
  per_vertex("uvs", m.uvs, [](const field& u) { return read_vectors<2>(u); });
  return m;
}

mesh read_procedural(const field& f) {
  const std::vector<std::string> shapes{"plane", "grid", "cube", "uv_sphere", "torus"};
  if (!f.value().is_object()) f.expected("an object with a \"shape\"");
  const int shape = f.required("shape", fmt::format("one of {}", fmt::join(shapes, ", "))).one_of(shapes);
  const auto number = [&](const char* key, float& out) {
    if (f.has(key)) out = f.child(key).positive_number();
  };
  const auto count = [&](const char* key, int& out, int at_least) {
    if (f.has(key)) out = f.child(key).integer(at_least);
  };
  switch (shape) {
    case 0: {
      f.require_object({"shape", "width", "depth"});
      plane_params p;
      number("width", p.width), number("depth", p.depth);
      return make_plane(p);
    }
    case 1: {
      f.require_object({"shape", "width", "depth", "columns", "rows"});
      grid_params p;
      number("width", p.width), number("depth", p.depth), count("columns", p.columns, 1), count("rows", p.rows, 1);
      return make_grid(p);
    }
    case 2: {
      f.require_object({"shape", "size"});
      cube_params p;
      number("size", p.size);
      return make_cube(p);
    }
    case 3: {
      f.require_object({"shape", "radius", "segments", "rings"});
      uv_sphere_params p;
      number("radius", p.radius), count("segments", p.segments, 3), count("rings", p.rings, 2);
      return make_uv_sphere(p);
    }
    default: {
      f.require_object({"shape", "major_radius", "minor_radius", "segments", "sides"});
      torus_params p;
      number("major_radius", p.major_radius), number("minor_radius", p.minor_radius);
      count("segments", p.segments, 3), count("sides", p.sides, 3);
      return make_torus(p);
    }
  }
}

object read_object(const field& f, size_t index) {
  f.require_object({"name", "triangles", "obj", "mesh", "transform", "color", "material", "texture"});
  object o;
  o.name = f.has("name") ? f.child("name").string() : fmt::format("objects[{}]", index);
  const int sources = int(f.has("triangles")) + int(f.has("obj")) + int(f.has("mesh"));
  if (sources != 1)
    f.fail(fmt::format("expected exactly one of \"triangles\", \"obj\" or \"mesh\", got {}", sources));
  if (f.has("triangles")) {
    o.mesh = read_triangles(f.child("triangles"));
  } else if (f.has("obj")) {
    o.source = mesh_source::obj;
    o.obj_path = f.child("obj").existing_file("OBJ");
    try {
      o.mesh = load_obj(o.obj_path);
    } catch (const std::runtime_error& e) {
      f.child("obj").fail(e.what());
    }
  } else {
    o.source = mesh_source::procedural;
    o.mesh = read_procedural(f.child("mesh"));
  }
  if (f.has("transform")) o.transform = read_transform(f.child("transform"));
  if (f.has("color")) o.color = f.child("color").color();
  if (f.has("material")) o.material = read_material(f.child("material"));
  if (f.has("texture")) o.texture = f.child("texture").existing_file("texture");
  return o;
}

light read_light(const field& f) {
  f.require_object({"position", "intensity"});
  light l;
  if (f.has("position")) l.position = f.child("position").vector<3>();
  if (f.has("intensity")) l.intensity = f.child("intensity").vector<3>();
  return l;
}

effects read_effects(const field& f) {
  f.require_object({"visibility", "msaa", "clipping", "wireframe", "shading", "lighting", "texture"});
  effects e;
  if (f.has("visibility")) e.visibility = static_cast<visibility>(f.child("visibility").one_of(visibility_names()));
  if (f.has("msaa")) {
    const field m = f.child("msaa");
    const std::string what = fmt::format("one of {}", fmt::join(msaa_values(), ", "));
    if (!m.value().is_number_integer()) m.expected(what);
    const auto samples = m.value().get<long long>();
    if (std::find(msaa_values().begin(), msaa_values().end(), samples) == msaa_values().end()) m.expected(what);
    e.msaa = static_cast<int>(samples);
  }
  if (f.has("clipping")) e.clipping = f.child("clipping").boolean();
  if (f.has("wireframe")) e.wireframe = f.child("wireframe").boolean();
  if (f.has("shading")) e.shading = static_cast<shading>(f.child("shading").one_of(shading_names()));
  if (f.has("lighting")) e.lighting = static_cast<lighting>(f.child("lighting").one_of(lighting_names()));
  if (f.has("texture")) e.texture = static_cast<texture_filter>(f.child("texture").one_of(texture_filter_names()));
  return e;
}

}  // namespace

scene parse_scene(const std::string& json_text, const std::string& file) {
  json document;
  try {
    document = json::parse(json_text);
  } catch (const json::exception& e) {  // a syntax error, or a number too large for a double
    throw scene_error(fmt::format("{}: not valid JSON (NaN and Infinity are not JSON numbers): {}", file, e.what()));
  }
  const field root(file, document, "");
  root.require_object({"width", "height", "camera", "objects", "lights", "effects"});
  scene s;
  if (root.has("width")) s.width = root.child("width").integer(1);
  if (root.has("height")) s.height = root.child("height").integer(1);
  if (root.has("camera")) s.camera = read_camera(root.child("camera"));
  const std::vector<field> objects = root.required("objects", "an array of objects").array("objects");
  for (size_t i = 0; i < objects.size(); ++i) s.objects.push_back(read_object(objects[i], i));
  if (root.has("lights"))
    for (const field& l : root.child("lights").array("lights")) s.lights.push_back(read_light(l));
  if (root.has("effects")) s.effects = read_effects(root.child("effects"));
  return s;
}

scene load_scene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw scene_error(fmt::format("{}: cannot open the scene file", path));
  std::stringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path);
}

}  // namespace rst
