#include "manifest.h"

#include <cstdlib>

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace grader {
namespace fs = std::filesystem;

const assignment_info& manifest::assignment(const std::string& name) const {
  const auto found = assignments.find(name);
  if (found != assignments.end()) return found->second;
  std::string known;
  for (const auto& [key, value] : assignments) known += (known.empty() ? "" : ", ") + key;
  throw std::invalid_argument("unknown assignment \"" + name + "\" (known: " + known + ")");
}

std::vector<std::string> manifest::with_upstream(const std::string& name) const {
  std::vector<std::string> result;
  const auto add = [&](const auto& self, const std::string& a) -> void {
    for (const std::string& up : assignment(a).upstream) self(self, up);
    if (std::find(result.begin(), result.end(), a) == result.end()) result.push_back(a);
  };
  add(add, name);
  return result;
}

std::vector<std::pair<std::string, task_file>> manifest::linked_tasks(const std::string& name) const {
  std::vector<std::pair<std::string, task_file>> result;
  for (const std::string& a : with_upstream(name)) {
    for (const task_file& task : assignment(a).tasks) result.emplace_back(a, task);
  }
  return result;
}

fs::path manifest::stub(const std::string& a, const std::string& file) const { return root / "assignments" / a / file; }
fs::path manifest::reference(const std::string& a, const std::string& file) const {
  return root / "reference" / a / file;
}
fs::path manifest::tests_dir(const std::string& a) const { return root / "grader" / "tests" / a; }
fs::path manifest::drivers_dir() const { return root / "grader" / "drivers"; }
fs::path manifest::expected_dir(const std::string& a) const { return root / "grader" / "expected" / a; }
fs::path manifest::cache_dir() const {
  const char* elsewhere = std::getenv("GRADER_CACHE_DIR");
  return elsewhere && *elsewhere ? fs::path(elsewhere) : build_dir / "grader-cache";
}

namespace {

template <typename T>
T field(const nlohmann::json& object, const char* key, const fs::path& file) {
  if (!object.contains(key)) throw std::runtime_error(file.string() + ": the manifest has no \"" + key + "\"");
  try {
    return object.at(key).get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": \"" + key + "\": " + e.what());
  }
}

std::vector<fs::path> paths(const std::vector<std::string>& strings) { return {strings.begin(), strings.end()}; }

}  // namespace

manifest load_manifest(const fs::path& file) {
  std::ifstream in(file);
  if (!in)
    throw std::runtime_error("cannot read the grader's manifest " + file.string() + " (build the project first)");
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  manifest m;
  m.file = file;
  m.root = field<std::string>(json, "root", file);
  m.build_dir = field<std::string>(json, "build_dir", file);
  m.compiler = field<std::string>(json, "compiler", file);
  m.compile_flags = field<std::vector<std::string>>(json, "compile_flags", file);
  m.link_options = field<std::vector<std::string>>(json, "link_options", file);
  m.system_include_dirs = paths(field<std::vector<std::string>>(json, "system_include_dirs", file));
  m.framework_archive = field<std::string>(json, "framework_archive", file);
  m.libraries = field<std::vector<std::string>>(json, "libraries", file);
  m.student_api_dirs = paths(field<std::vector<std::string>>(json, "student_api_dirs", file));
  m.engine_include_dirs = paths(field<std::vector<std::string>>(json, "engine_include_dirs", file));
  for (const auto& library : field<nlohmann::json>(json, "engine_libraries", file)) {
    m.engine_libraries.push_back({field<std::string>(library, "folder", file), field<std::string>(library, "archive", file)});
  }
  m.sanitize = json.value("sanitize", false);
  m.has_reference = json.value("has_reference", true);
  const nlohmann::json assignments = field<nlohmann::json>(json, "assignments", file);
  for (const auto& [name, entry] : assignments.items()) {
    assignment_info info;
    info.name = name;
    const nlohmann::json tasks = field<nlohmann::json>(entry, "tasks", file);
    for (const auto& task : tasks) {
      info.tasks.push_back({field<std::string>(task, "id", file), field<std::string>(task, "file", file),
                            task.value("title", std::string())});
    }
    info.upstream = field<std::vector<std::string>>(entry, "upstream", file);
    info.include_dirs = paths(field<std::vector<std::string>>(entry, "include_dirs", file));
    info.fills_triangles = entry.value("fills_triangles", false);
    m.assignments.emplace(name, std::move(info));
  }
  return m;
}

fs::path default_manifest_path() {
  if (const char* env = std::getenv("GRADER_MANIFEST"); env && *env) return env;
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (error) return "grader/manifest.json";
  return self.parent_path().parent_path() / "grader" / "manifest.json";
}

}  // namespace grader
