#include "kit_contents.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace grader {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

[[noreturn]] void fail(const fs::path& file, const std::string& field, const std::string& what) {
  throw std::runtime_error(file.string() + (field.empty() ? "" : ": \"" + field + "\"") + ": " + what);
}

// A path relative to the repository that stays inside it.
std::string relative_path(const fs::path& file, const json& value, const std::string& field) {
  if (!value.is_string() || value.get<std::string>().empty())
    fail(file, field, "expected a non-empty path relative to the repository");
  const std::string path = value;
  const fs::path p(path);
  if (p.is_absolute() || path.find('\\') != std::string::npos) fail(file, field, "expected a relative path with '/'");
  for (const fs::path& part : p) {
    if (part == "..") fail(file, field, "\"..\" leaves the repository");
  }
  return path;
}

// contents[key]: {"about": text, ...}.
const json& entry(const fs::path& file, const json& contents, const std::string& key) {
  if (!contents.contains(key)) fail(file, key, "missing");
  const json& e = contents[key];
  if (!e.is_object()) fail(file, key, "expected an object {\"about\": ..., ...}");
  if (!e.contains("about") || !e["about"].is_string() || e["about"].get<std::string>().empty())
    fail(file, key + ".about", "expected a non-empty text saying what the list is for");
  return e;
}

std::vector<std::string> paths_field(const fs::path& file, const json& contents, const std::string& key) {
  const json& e = entry(file, contents, key);
  if (!e.contains("paths")) fail(file, key + ".paths", "missing");
  if (!e["paths"].is_array() || e["paths"].empty()) fail(file, key + ".paths", "expected a non-empty array of paths");
  std::vector<std::string> paths;
  for (size_t i = 0; i < e["paths"].size(); ++i)
    paths.push_back(relative_path(file, e["paths"][i], key + ".paths[" + std::to_string(i) + "]"));
  return paths;
}

std::string path_field(const fs::path& file, const json& contents, const std::string& key) {
  const json& e = entry(file, contents, key);
  if (!e.contains("path")) fail(file, key + ".path", "missing");
  return relative_path(file, e["path"], key + ".path");
}

}  // namespace

fs::path kit_contents_file(const fs::path& root) { return root / "grader" / "kit" / "contents.json"; }

kit_contents load_kit_contents(const fs::path& file) {
  std::ifstream in(file);
  if (!in) fail(file, "", "cannot be read (it lists what the student kit holds)");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    fail(file, "", std::string("is not valid JSON: ") + e.what());
  }
  if (!j.is_object()) fail(file, "", "expected an object of lists");
  kit_contents c;
  c.file = file;
  c.build_files = paths_field(file, j, "build_files");
  c.build_trees = paths_field(file, j, "build_trees");
  c.kit_files = paths_field(file, j, "kit_files");
  c.kit_trees = paths_field(file, j, "kit_trees");
  c.left_out = paths_field(file, j, "left_out");
  c.kit_readme = path_field(file, j, "kit_readme");
  c.kit_workflow = path_field(file, j, "kit_workflow");
  return c;
}

bool is_left_out(const kit_contents& contents, const std::string& relative) {
  for (const std::string& path : contents.left_out) {
    if (relative == path || relative.rfind(path + "/", 0) == 0) return true;
  }
  return false;
}

}  // namespace grader
