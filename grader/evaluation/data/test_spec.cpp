#include "evaluation/data/test_spec.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "drivers/scene_test_input.h"
#include "evaluation/data/functions.h"
#include "scene_loader.h"

namespace grader {

std::string to_string(visibility v) {
  switch (v) {
    case visibility::visible:
      return "visible";
    case visibility::hidden:
      return "hidden";
    case visibility::after_due_date:
      return "after_due_date";
    case visibility::after_published:
      return "after_published";
  }
  return "hidden";
}

namespace {

using nlohmann::json;

// The tasks of the assignments this kit has; another assignment's tasks only need the A<n>T<k> form.
const std::map<std::string, std::vector<std::string>>& known_tasks() {
  static const std::map<std::string, std::vector<std::string>> tasks{
      {"a0", {"A0T1", "A0T2", "A0T3", "A0T4", "A0T5", "A0T6", "A0T7"}},
      {"a1", {"A1T1", "A1T2", "A1T3", "A1T4"}},
      {"a2", {"A2T1", "A2T2", "A2T3"}},
      {"a3", {"A3T1", "A3T2", "A3T3", "A3T4", "A3T5", "A3T6"}},
  };
  return tasks;
}

// The tasks that fill triangles: one sample per pixel, and several.
struct fill_tasks {
  std::string single, multi;
};
const std::map<std::string, fill_tasks>& filling() {
  static const std::map<std::string, fill_tasks> f{{"a2", {"A2T2", "A2T3"}}};
  return f;
}

class checker {
 public:
  explicit checker(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw spec_error(file_.string() + ": " + (field.empty() ? "" : "\"" + field + "\": ") + what);
  }

  static std::string show(const json& j) {
    std::string s = j.dump();
    return s.size() > 60 ? s.substr(0, 57) + "..." : s;
  }

  const json& require(const json& obj, const std::string& key, const std::string& path) const {
    if (!obj.contains(key)) fail(path + key, "missing; expected " + expected_for(key));
    return obj.at(key);
  }

  double number(const json& j, const std::string& field, double lo = -HUGE_VAL, double hi = HUGE_VAL) const {
    if (!j.is_number()) fail(field, show(j) + " is not a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(field, "is not finite");
    if (v < lo || v > hi) {
      std::ostringstream range;
      range << v << " is out of range; expected a number in [" << lo << ", " << hi << "]";
      fail(field, range.str());
    }
    return v;
  }

  long integer(const json& j, const std::string& field, long lo, long hi) const {
    if (!j.is_number_integer()) fail(field, show(j) + " is not an integer");
    const long v = j.get<long>();
    if (v < lo || v > hi)
      fail(field, std::to_string(v) + " is out of range; expected " + std::to_string(lo) + ".." + std::to_string(hi));
    return v;
  }

  bool boolean(const json& j, const std::string& field) const {
    if (!j.is_boolean()) fail(field, show(j) + " is not true or false");
    return j.get<bool>();
  }

  std::string string(const json& j, const std::string& field) const {
    if (!j.is_string() || j.get<std::string>().empty()) fail(field, show(j) + " is not a non-empty string");
    return j.get<std::string>();
  }

  void vector(const json& j, const std::string& field, size_t n) const {
    if (!j.is_array() || j.size() != n) fail(field, show(j) + " is not a list of " + std::to_string(n) + " numbers");
    for (size_t i = 0; i < n; ++i) number(j[i], field + "[" + std::to_string(i) + "]");
  }

  void triangle(const json& j, const std::string& field) const {
    if (!j.is_array() || j.size() != 3) fail(field, show(j) + " is not 3 vertices [[x, y, z], [x, y, z], [x, y, z]]");
    for (size_t i = 0; i < 3; ++i) vector(j[i], field + "[" + std::to_string(i) + "]", 3);
  }

  void only_keys(const json& obj, const std::string& path, const std::set<std::string>& allowed) const {
    for (auto it = obj.begin(); it != obj.end(); ++it)
      if (!allowed.count(it.key())) {
        std::string list;
        for (const std::string& k : allowed) list += (list.empty() ? "" : ", ") + k;
        fail(path + it.key(), "unknown field; expected one of " + list);
      }
  }

  void no_expectations(const json& j, const std::string& path) const {
    if (j.is_object())
      for (auto it = j.begin(); it != j.end(); ++it) {
        std::string key = it.key();
        std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return std::tolower(c); });
        if (key.rfind("expect", 0) == 0)
          fail(path + it.key(), "an input never holds expected outputs: the reference driver computes them");
        no_expectations(it.value(), path + it.key() + ".");
      }
    else if (j.is_array())
      for (size_t i = 0; i < j.size(); ++i) no_expectations(j[i], path + std::to_string(i) + ".");
  }

  static std::string expected_for(const std::string& key) {
    static const std::map<std::string, std::string> what{
        {"id", "a unique id of lower-case letters, digits, '-', '_' and '.'"},
        {"name", "the name shown to students, starting with a task id"},
        {"tasks", "the list of task ids the test exercises, e.g. [\"A2T2\"]"},
        {"points", "a number >= 0"},
        {"input", "an object with a \"kind\""},
        {"metric", "an object with a \"kind\""},
        {"kind", "the kind"},
        {"function", "a task function's name"},
        {"width", "an integer"},
        {"height", "an integer"},
        {"triangles", "a list of {\"v\": [[x, y, z], [x, y, z], [x, y, z]], \"color\": [r, g, b]}"},
        {"v", "3 vertices [[x, y, z], [x, y, z], [x, y, z]]"},
        {"color", "[r, g, b] in 0..255"},
        {"angle", "the model's rotation in degrees"},
    };
    auto it = what.find(key);
    return it == what.end() ? "a value" : it->second;
  }

 private:
  std::filesystem::path file_;
};

void check_args(const checker& c, const function_info& f, const json& args, const std::string& field) {
  if (!args.is_array() || args.size() != f.args.size())
    c.fail(field, checker::show(args) + " is not a list of the " + std::to_string(f.args.size()) + " arguments of " +
                      f.signature);
  for (size_t i = 0; i < f.args.size(); ++i) {
    const std::string at = field + "[" + std::to_string(i) + "]";
    const json& a = args[i];
    switch (f.args[i]) {
      case arg_kind::number:
        c.number(a, at);
        break;
      case arg_kind::integer:
        c.integer(a, at, -(1L << 30), 1L << 30);
        break;
      case arg_kind::vec2:
        c.vector(a, at, 2);
        break;
      case arg_kind::vec3:
        c.vector(a, at, 3);
        break;
      case arg_kind::triangle:
        c.triangle(a, at);
        break;
      case arg_kind::triangles:
        if (!a.is_array() || a.empty()) c.fail(at, "expected " + to_string(f.args[i]));
        for (size_t k = 0; k < a.size(); ++k) c.triangle(a[k], at + "[" + std::to_string(k) + "]");
        break;
      case arg_kind::numbers:
        if (!a.is_array()) c.fail(at, "expected " + to_string(f.args[i]));
        for (size_t k = 0; k < a.size(); ++k) c.number(a[k], at + "[" + std::to_string(k) + "]");
        break;
      case arg_kind::points3:
        if (!a.is_array() || a.empty()) c.fail(at, "expected " + to_string(f.args[i]));
        for (size_t k = 0; k < a.size(); ++k) c.vector(a[k], at + "[" + std::to_string(k) + "]", 3);
        break;
      case arg_kind::texture:
        if (!a.is_string() || (a != "checker" && a != "height")) c.fail(at, "expected " + to_string(f.args[i]));
        break;
    }
  }
}

bool has_task(const test_spec& t, const std::string& task) {
  return std::find(t.tasks.begin(), t.tasks.end(), task) != t.tasks.end();
}

void check_samples_tasks(const checker& c, const test_spec& t, int samples) {
  auto f = filling().find(t.assignment);
  if (f == filling().end())
    c.fail("input.kind", "filled triangles need an assignment with a rasterization task; " + t.assignment +
                             " has none (draw a scene as a wireframe: \"effects\": {\"wireframe\": true})");
  const std::string& task = samples > 1 ? f->second.multi : f->second.single;
  if (!has_task(t, task))
    c.fail("tasks",
           "a " + std::to_string(samples) + "-sample rasterization runs " + task + ", which is not in \"tasks\"");
}

// The repository that a "scene_file" is relative to: the kit's root (a compile definition).
std::filesystem::path repository_root() { return GRADER_REPOSITORY_ROOT; }

// A scene input (scene_test_input.h): the scene, inline or from a scene file of the repository,
// read with the framework's scene loader, and what the test adds to it. A scene file's content
// replaces "scene_file" in t.input, so that the driver gets the scene inline (and a run's key
// hashes the scene itself).
void check_scene_input(const checker& c, test_spec& t) {
  const json& in = t.input;
  c.only_keys(in, "input.", {"kind", "scene", "scene_file", "angle", "rotation_axis", "sample_pattern", "transform_screen"});
  if (in.contains("scene") == in.contains("scene_file"))
    c.fail("input.scene",
           "give either \"scene\" (a scene, docs/students/scenes.md) or \"scene_file\" (a scene file of the repository, "
           "e.g. \"scenes/a2_two_triangles.json\"), not both or neither");
  rst::scene scene;
  json inline_scene;
  std::string scene_file;  // as the test names it
  if (in.contains("scene_file")) {
    const std::filesystem::path relative = c.string(in["scene_file"], "input.scene_file");
    if (relative.is_absolute())
      c.fail("input.scene_file", "\"" + relative.string() + "\" is absolute; expected a path relative to the repository");
    const std::filesystem::path file = repository_root() / relative;
    scene_file = relative.string();
    try {
      scene = rst::load_scene(file.string());
    } catch (const rst::scene_error& e) {
      c.fail("input.scene_file", e.what());
    }
    std::ifstream text(file);
    inline_scene = json::parse(text);
  } else {
    inline_scene = in["scene"];
    if (!inline_scene.is_object()) c.fail("input.scene", "expected a scene (docs/students/scenes.md), an object");
    try {
      scene = rst::parse_scene(inline_scene.dump(), t.file.string() + ": input.scene");
    } catch (const rst::scene_error& e) {
      throw spec_error(e.what());
    }
  }
  scene_test::drawing d;
  try {
    d = scene_test::drawing_of(scene, in);
  } catch (const scene_test::refused& e) {
    if (e.field.rfind("scene.", 0) == 0 && !scene_file.empty())
      c.fail("input.scene_file", scene_file + ": " + e.field.substr(6) + ": " + e.what());
    c.fail("input." + e.field, e.what());
  }
  if (d.filled) check_samples_tasks(c, t, d.samples);
  c.number(c.require(in, "angle", "input."), "input.angle");
  // With a rotation_axis the driver calls get_rotation (A1T3) instead of get_model_matrix (A1T1).
  if (in.contains("rotation_axis")) c.vector(in["rotation_axis"], "input.rotation_axis", 3);
  if (in.contains("transform_screen")) {
    const json& ts = in["transform_screen"];
    if (!ts.is_object()) c.fail("input.transform_screen", "expected an object");
    c.only_keys(ts, "input.transform_screen.", {"depth_reversed", "offset", "drop_clockwise"});
    if (ts.contains("depth_reversed")) c.boolean(ts["depth_reversed"], "input.transform_screen.depth_reversed");
    if (ts.contains("drop_clockwise")) c.boolean(ts["drop_clockwise"], "input.transform_screen.drop_clockwise");
    if (ts.contains("offset")) c.vector(ts["offset"], "input.transform_screen.offset", 2);
  }
  t.scene = test_spec::scene_drawing{d.filled, d.samples, d.triangles, scene.width, scene.height};
  t.input.erase("scene_file");
  t.input["scene"] = std::move(inline_scene);
}

void check_call_input(const checker& c, const test_spec& t) {
  const json& in = t.input;
  c.only_keys(in, "input.", {"kind", "function", "args", "calls"});
  const std::string name = c.string(c.require(in, "function", "input."), "input.function");
  const function_info* f = find_function(t.assignment, name);
  if (!f) {
    std::string list;
    for (const function_info& g : all_functions())
      if (g.assignment == t.assignment) list += (list.empty() ? "" : ", ") + g.name;
    c.fail("input.function", "\"" + name + "\" is not a function of " + t.assignment + "; expected one of " + list);
  }
  if (!has_task(t, f->task)) c.fail("tasks", name + " is task " + f->task + ", which is not in \"tasks\"");
  if (in.contains("args") == in.contains("calls"))
    c.fail("input.args",
           "give either \"args\" (one call) or \"calls\" (a list of argument lists), not both or neither");
  if (in.contains("args")) {
    check_args(c, *f, in["args"], "input.args");
  } else {
    if (!in["calls"].is_array() || in["calls"].empty())
      c.fail("input.calls", "expected a non-empty list of argument lists");
    for (size_t i = 0; i < in["calls"].size(); ++i)
      check_args(c, *f, in["calls"][i], "input.calls[" + std::to_string(i) + "]");
  }
}

void check_screen_triangles_input(const checker& c, const test_spec& t) {
  const json& in = t.input;
  c.only_keys(in, "input.", {"kind", "width", "height", "samples", "triangles", "count_writes"});
  if (in.contains("count_writes")) c.boolean(in["count_writes"], "input.count_writes");
  c.integer(c.require(in, "width", "input."), "input.width", 1, 4096);
  c.integer(c.require(in, "height", "input."), "input.height", 1, 4096);
  const long samples = in.contains("samples") ? c.integer(in["samples"], "input.samples", 1, 4) : 1;
  if (samples != 1 && samples != 4) c.fail("input.samples", "expected 1 or 4 (the 2 x 2 grid)");
  check_samples_tasks(c, t, int(samples));
  const json& tris = c.require(in, "triangles", "input.");
  if (!tris.is_array() || tris.empty()) c.fail("input.triangles", "expected " + checker::expected_for("triangles"));
  for (size_t i = 0; i < tris.size(); ++i) {
    const std::string at = "input.triangles[" + std::to_string(i) + "]";
    if (!tris[i].is_object()) c.fail(at, "expected {\"v\": ..., \"color\": ...}");
    c.only_keys(tris[i], at + ".", {"v", "color"});
    c.triangle(c.require(tris[i], "v", at + "."), at + ".v");
    c.vector(c.require(tris[i], "color", at + "."), at + ".color", 3);
    for (int k = 0; k < 3; ++k) c.number(tris[i]["color"][k], at + ".color[" + std::to_string(k) + "]", 0, 255);
  }
}

// A3T1's input: screen-space triangles with per-vertex w and attributes; the driver's fragment
// shader shows one interpolated attribute as the pixel's colour.
void check_shaded_triangles_input(const checker& c, const test_spec& t) {
  const json& in = t.input;
  c.only_keys(in, "input.", {"kind", "width", "height", "shader", "triangles"});
  if (!has_task(t, "A3T1")) c.fail("tasks", "shaded triangles are filled by A3T1, which is not in \"tasks\"");
  c.integer(c.require(in, "width", "input."), "input.width", 1, 4096);
  c.integer(c.require(in, "height", "input."), "input.height", 1, 4096);
  const json& shader = c.require(in, "shader", "input.");
  if (shader != "color" && shader != "tex_coords" && shader != "normal" && shader != "normal_raw")
    c.fail("input.shader", "expected \"color\", \"tex_coords\", \"normal\" or \"normal_raw\"");
  const json& tris = c.require(in, "triangles", "input.");
  if (!tris.is_array() || tris.empty()) c.fail("input.triangles", "expected a non-empty list of triangles");
  for (size_t i = 0; i < tris.size(); ++i) {
    const std::string at = "input.triangles[" + std::to_string(i) + "]";
    if (!tris[i].is_object()) c.fail(at, "expected {\"v\": ..., \"w\": ..., \"colors\": ...}");
    c.only_keys(tris[i], at + ".", {"v", "w", "colors", "normals", "tex_coords"});
    c.triangle(c.require(tris[i], "v", at + "."), at + ".v");
    c.vector(c.require(tris[i], "w", at + "."), at + ".w", 3);
    for (const char* key : {"colors", "normals", "tex_coords"}) {
      const json& a = c.require(tris[i], key, at + ".");
      const std::string field = at + "." + key;
      if (!a.is_array() || a.size() != 3) c.fail(field, "expected one value per vertex (3)");
      const size_t size = key == std::string("tex_coords") ? 2 : 3;
      for (int k = 0; k < 3; ++k) c.vector(a[k], field + "[" + std::to_string(k) + "]", size);
    }
  }
}

void check_input(const checker& c, test_spec& t) {
  const json& in = t.input;
  if (!in.is_object()) c.fail("input", "expected an object with a \"kind\"");
  c.no_expectations(in, "input.");
  const std::string kind = c.string(c.require(in, "kind", "input."), "input.kind");
  if (kind == "build") {
    c.only_keys(in, "input.", {"kind"});
  } else if (kind == "call") {
    check_call_input(c, t);
  } else if (kind == "screen_triangles") {
    check_screen_triangles_input(c, t);
  } else if (kind == "shaded_triangles") {
    check_shaded_triangles_input(c, t);
  } else if (kind == "scene") {
    check_scene_input(c, t);
  } else {
    c.fail("input.kind",
           "\"" + kind + "\" is unknown; expected call, screen_triangles, shaded_triangles, scene or build");
  }
}

// The metric must fit the input.
void check_metric_fits_input(const checker& c, const test_spec& t, const json& m) {
  const metric_spec& spec = t.metric;
  const std::string kind = t.input["kind"];
  if ((spec.kind == "build") != (kind == "build"))
    c.fail("metric.kind", "a build test has input kind \"build\" and metric kind \"build\", both or neither");
  if (kind == "call") {
    const function_info* f = find_function(t.assignment, t.input["function"]);
    const bool matrix = f->result == result_kind::matrix3 || f->result == result_kind::matrix4;
    if (spec.kind == "matrix" && !matrix) c.fail("metric.kind", f->name + " does not return a matrix");
    if (spec.kind == "boolean" && f->result != result_kind::boolean)
      c.fail("metric.kind", f->name + " does not return true or false");
    if (spec.kind == "values" && (matrix || f->result == result_kind::boolean))
      c.fail("metric.kind", std::string("use \"") + (matrix ? "matrix" : "boolean") + "\" for " + f->name);
    if (spec.kind == "coverage" || spec.kind == "image")
      c.fail("metric.kind", "\"" + spec.kind + "\" compares images; a call returns values");
    if (spec.kind == "boolean" && m.contains("ambiguous_distance") && f->name != "insideTriangle" &&
        f->name != "point_in_triangle")
      c.fail("metric.ambiguous_distance", "only for a point-in-triangle function");
  } else if (kind == "shaded_triangles") {
    if (spec.kind != "image") c.fail("metric.kind", "shaded triangles are compared with \"image\"");
  } else if (kind == "screen_triangles" || kind == "scene") {
    if (spec.kind != "coverage" && spec.kind != "image")
      c.fail("metric.kind", "an image is compared with \"coverage\" or \"image\"");
    if (spec.kind == "coverage" && kind == "scene" && !t.scene->filled)
      c.fail("metric.kind", "\"coverage\" needs filled triangles; compare a wireframe with \"image\"");
    if (m.contains("shared_edge_tolerance") &&
        (kind != "screen_triangles" || !t.input.value("count_writes", false) || samples_per_pixel(t) != 1))
      c.fail("metric.shared_edge_tolerance",
             "needs a one-sample \"screen_triangles\" input with \"count_writes\": true");
  }
}

void check_metric(const checker& c, test_spec& t, const json& m) {
  if (!m.is_object()) c.fail("metric", "expected an object with a \"kind\"");
  metric_spec& spec = t.metric;
  spec.kind = c.string(c.require(m, "kind", "metric."), "metric.kind");
  static const std::map<std::string, std::set<std::string>> params{
      {"matrix", {"abs_tolerance", "rel_tolerance", "homogeneous_scale", "error_scale"}},
      {"values", {"abs_tolerance", "rel_tolerance", "error_scale", "components"}},
      {"boolean", {"ambiguous_distance"}},
      {"throws", {}},
      {"coverage", {"ambiguous_distance", "depth_tie", "colour_threshold", "depth_tolerance", "shared_edge_tolerance"}},
      {"image", {"colour_threshold", "position_allowance"}},
      {"build", {}},
  };
  auto p = params.find(spec.kind);
  if (p == params.end())
    c.fail("metric.kind", "\"" + spec.kind +
                              "\" is unknown; expected matrix, values, boolean, throws, coverage, image "
                              "or build");
  std::set<std::string> allowed = p->second;
  allowed.insert({"kind", "full_credit_at", "zero_credit_at"});
  c.only_keys(m, "metric.", allowed);
  spec.full_credit_at = m.contains("full_credit_at") ? c.number(m["full_credit_at"], "metric.full_credit_at", 0) : 0;
  spec.zero_credit_at = m.contains("zero_credit_at") ? c.number(m["zero_credit_at"], "metric.zero_credit_at", 0) : 1;
  if (!(spec.zero_credit_at > spec.full_credit_at))
    c.fail("metric.zero_credit_at", "must be larger than full_credit_at (" + std::to_string(spec.full_credit_at) + ")");
  spec.params = json::object();
  for (auto it = m.begin(); it != m.end(); ++it) {
    const std::string& k = it.key();
    if (k == "kind" || k == "full_credit_at" || k == "zero_credit_at") continue;
    if (k == "homogeneous_scale")
      c.boolean(it.value(), "metric." + k);
    else if (k == "position_allowance")
      c.integer(it.value(), "metric." + k, 0, 3);
    else if (k == "components")
      c.integer(it.value(), "metric." + k, 1, 16);
    else
      c.number(it.value(), "metric." + k, 0);
    spec.params[k] = it.value();
  }
  check_metric_fits_input(c, t, m);
}


// The test file's JSON object, with no keys but the known ones.
json read_test_file(const checker& c, const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) c.fail("", "cannot be read");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    c.fail("", std::string("is not valid JSON: ") + e.what());
  }
  if (!j.is_object()) c.fail("", "expected a JSON object with id, name, tasks, points, visibility, input and metric");
  c.only_keys(
      j, "",
      {"id", "name", "tasks", "points", "visibility", "time_limit_s", "input", "metric", "rubric", "bonus", "convention",
       "comment"});
  return j;
}

void check_id(const checker& c, const std::string& id) {
  for (char ch : id)
    if (!(std::islower(static_cast<unsigned char>(ch)) || std::isdigit(static_cast<unsigned char>(ch)) || ch == '-' ||
          ch == '_' || ch == '.'))
      c.fail("id",
             "\"" + id + "\" has the character '" + std::string(1, ch) + "'; expected " + checker::expected_for("id"));
}

// "A1" for a1: the start of the assignment's task ids.
std::string task_prefix(const std::string& assignment) {
  std::string prefix = assignment;
  std::transform(prefix.begin(), prefix.end(), prefix.begin(), [](unsigned char ch) { return std::toupper(ch); });
  return prefix;
}

// Fails unless `task` is one of the assignment's (the known ones, or <prefix>T<digits> for an
// assignment not known).
void check_task(const checker& c, const std::string& assignment, const std::string& task, const std::string& field) {
  const std::string prefix = task_prefix(assignment);
  auto known = known_tasks().find(assignment);
  bool ok;
  if (known != known_tasks().end()) {
    ok = std::find(known->second.begin(), known->second.end(), task) != known->second.end();
  } else {
    ok = task.size() > prefix.size() + 1 && task.rfind(prefix + "T", 0) == 0 &&
         std::all_of(task.begin() + prefix.size() + 1, task.end(), [](unsigned char ch) { return std::isdigit(ch); });
  }
  if (ok) return;
  std::string list;
  if (known != known_tasks().end())
    for (const std::string& k : known->second) list += (list.empty() ? "" : ", ") + k;
  else
    list = prefix + "T1, " + prefix + "T2, ...";
  c.fail(field, "\"" + task + "\" is not a task of " + assignment + "; expected " + list);
}

void read_tasks(const checker& c, test_spec& t, const json& tasks) {
  if (!tasks.is_array()) c.fail("tasks", "expected " + checker::expected_for("tasks"));
  for (size_t i = 0; i < tasks.size(); ++i) {
    const std::string field = "tasks[" + std::to_string(i) + "]";
    const std::string task = c.string(tasks[i], field);
    check_task(c, t.assignment, task, field);
    if (has_task(t, task)) c.fail(field, "\"" + task + "\" is listed twice");
    t.tasks.push_back(task);
  }
}

visibility read_visibility(const checker& c, const json& j) {
  const std::string v = c.string(j, "visibility");
  if (v == "visible") return visibility::visible;
  if (v == "hidden") return visibility::hidden;
  if (v == "after_due_date") return visibility::after_due_date;
  if (v == "after_published") return visibility::after_published;
  c.fail("visibility", "\"" + v +
                           "\" is not a Gradescope visibility; expected visible, hidden, after_due_date or "
                           "after_published");
}

// A test that runs a driver exercises some task, and its name starts with one of them.
void check_tasks_named(const checker& c, const test_spec& t) {
  if (t.tasks.empty())
    c.fail("tasks",
           "is empty; expected the task ids the test exercises, e.g. [\"" + task_prefix(t.assignment) + "T1\"]");
  bool named = false;
  for (const std::string& task : t.tasks) named = named || t.name.rfind(task, 0) == 0;
  if (!named) c.fail("name", "\"" + t.name + "\" does not start with one of its tasks (" + t.tasks[0] + ", ...)");
}

}  // namespace

test_spec load_test(const std::filesystem::path& file, const std::string& assignment) {
  const checker c(file);
  const json j = read_test_file(c, file);
  test_spec t;
  t.file = file;
  t.assignment = assignment;
  t.id = c.string(c.require(j, "id", ""), "id");
  check_id(c, t.id);
  t.name = c.string(c.require(j, "name", ""), "name");
  read_tasks(c, t, c.require(j, "tasks", ""));
  t.points = c.number(c.require(j, "points", ""), "points", 0, 1000);
  if (j.contains("visibility")) t.visibility = read_visibility(c, j["visibility"]);
  if (j.contains("time_limit_s")) t.time_limit_s = c.number(j["time_limit_s"], "time_limit_s", 0.1, 600);
  if (j.contains("bonus")) t.bonus = c.boolean(j["bonus"], "bonus");
  if (j.contains("convention")) t.convention = c.string(j["convention"], "convention");
  if (j.contains("comment") && !j["comment"].is_string()) c.fail("comment", "expected a string");

  t.input = c.require(j, "input", "");
  check_input(c, t);
  const bool build = t.input["kind"] == "build";
  if (!build) check_tasks_named(c, t);
  check_metric(c, t, c.require(j, "metric", ""));
  t.rubric = j.contains("rubric") ? c.string(j["rubric"], "rubric") : build ? "format" : t.tasks[0];
  return t;
}

int samples_per_pixel(const test_spec& t) { return t.scene ? t.scene->samples : t.input.value("samples", 1); }
int image_width(const test_spec& t) { return t.scene ? t.scene->width : t.input.value("width", 0); }
int image_height(const test_spec& t) { return t.scene ? t.scene->height : t.input.value("height", 0); }

std::vector<test_spec> load_tests(const std::vector<std::filesystem::path>& folders, const std::string& assignment) {
  std::vector<std::filesystem::path> files;
  for (const std::filesystem::path& folder : folders) {
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
      throw spec_error(folder.string() + ": is not a folder of test files");
    std::vector<std::filesystem::path> here;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(folder, ec))
      if (entry.is_regular_file() && entry.path().extension() == ".json") here.push_back(entry.path());
    if (ec) throw spec_error(folder.string() + ": cannot be listed: " + ec.message());
    std::sort(here.begin(), here.end(), [](const auto& a, const auto& b) {
      return a.filename() != b.filename() ? a.filename() < b.filename() : a < b;
    });
    files.insert(files.end(), here.begin(), here.end());
  }
  std::vector<test_spec> tests;
  std::map<std::string, std::filesystem::path> seen;
  for (const std::filesystem::path& f : files) {
    test_spec t = load_test(f, assignment);
    auto [it, fresh] = seen.emplace(t.id, f);
    if (!fresh) throw spec_error(f.string() + ": \"id\": \"" + t.id + "\" is also the id of " + it->second.string());
    tests.push_back(std::move(t));
  }
  return tests;
}

}  // namespace grader
