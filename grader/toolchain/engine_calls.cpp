#include "toolchain/engine_calls.h"

#include <cxxabi.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "common/job_pool.h"
#include "common/temp_dir.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

// Every definition, strong or weak.
std::set<std::string> definitions(const object_symbols& s) {
  std::set<std::string> all = s.defined;
  all.insert(s.weak.begin(), s.weak.end());
  return all;
}

// A source that includes every header of `folder`: compiled with -fkeep-inline-functions, its
// object defines every inline function those headers (and what they include) declare.
fs::path write_probe(const fs::path& folder, const fs::path& probe_dir, const std::string& name) {
  std::vector<fs::path> headers;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() == ".h") headers.push_back(entry.path());
  }
  std::sort(headers.begin(), headers.end());
  const fs::path source = probe_dir / ("probe_" + name + ".cpp");
  std::ofstream out(source);
  for (const fs::path& header : headers) out << "#include \"" << header.string() << "\"\n";
  if (!out) throw std::runtime_error("cannot write " + source.string());
  return source;
}

}  // namespace

bool in_namespace_rst(const std::string& m) {
  if (m.rfind("_Z", 0) != 0) return false;
  size_t i = 2;
  while (m.compare(i, 2, "TV") == 0 || m.compare(i, 2, "TT") == 0 || m.compare(i, 2, "TI") == 0 ||
         m.compare(i, 2, "TS") == 0 || m.compare(i, 2, "GV") == 0)
    i += 2;
  while (i < m.size() && m[i] == 'Z') ++i;
  if (i >= m.size() || m[i] != 'N') return false;
  ++i;
  while (i < m.size() && (m[i] == 'r' || m[i] == 'V' || m[i] == 'K' || m[i] == 'R' || m[i] == 'O')) ++i;
  return m.compare(i, 4, "3rst") == 0;
}

std::string demangled(const std::string& name) {
  int status = 0;
  const std::unique_ptr<char, void (*)(void*)> text(abi::__cxa_demangle(name.c_str(), nullptr, nullptr, &status),
                                                     std::free);
  return status == 0 && text ? std::string(text.get()) : name;
}

void to_json(nlohmann::json& j, const engine_symbols& e) { j = {{"folder_of", e.folder_of}, {"strong", e.strong}}; }

void from_json(const nlohmann::json& j, engine_symbols& e) {
  e.folder_of = j.at("folder_of").get<std::map<std::string, std::string>>();
  e.strong = j.at("strong").get<std::set<std::string>>();
}

engine_symbols read_engine_symbols(const manifest& kit, const toolchain& tools, const kit_headers& headers,
                                   const fs::path& probe_dir, int jobs, const sandbox& box) {
  // Index k < n: the engine's folders, in the manifest's order (each includes only those before
  // it, and the course); index n: the course.
  const size_t n = kit.engine_libraries.size();
  std::vector<fs::path> folders, archives;
  for (const engine_library& library : kit.engine_libraries) {
    folders.push_back(kit.root / library.folder);
    archives.push_back(library.archive);
  }
  folders.push_back(kit.student_api_dirs.at(0));
  archives.push_back(kit.framework_archive);
  make_folder(probe_dir);
  std::vector<object_symbols> probed(n + 1), archived(n + 1);
  std::vector<std::string> failed(n + 1);
  parallel_for(n + 1, jobs, [&](size_t k) {
    try {
      const fs::path source = write_probe(folders[k], probe_dir, std::to_string(k));
      const fs::path object = probe_dir / ("probe_" + std::to_string(k) + ".o");
      const build_step step =
          compile_trusted(tools, headers, source, kit.engine_include_dirs, object, {"-O0", "-fkeep-inline-functions"});
      if (!step.ok) throw std::runtime_error("the probe of " + folders[k].string() + "'s headers does not compile:\n" + step.log);
      probed[k] = read_symbols(object, box);
      if (!archives[k].empty()) archived[k] = read_symbols(archives[k], box);  // the pipeline's: none
    } catch (const std::exception& e) {
      failed[k] = e.what();
    }
  });
  for (const std::string& why : failed) {
    if (!why.empty()) throw std::runtime_error("the engine's names: " + why);
  }
  std::set<std::string> course = definitions(probed[n]);
  for (const std::string& name : definitions(archived[n])) course.insert(name);
  const auto engine_only = [&](const std::string& name) { return in_namespace_rst(name) && !course.count(name); };
  engine_symbols e;
  // An inline function belongs to the first folder whose headers define it; an archive's strong
  // definition to that archive's folder; a weak copy no header probe saw (a template's instance),
  // to the first archive holding it.
  for (size_t k = 0; k < n; ++k) {
    for (const std::string& name : definitions(probed[k]))
      if (engine_only(name)) e.folder_of.emplace(name, kit.engine_libraries[k].folder);
  }
  for (size_t k = 0; k < n; ++k) {
    for (const std::string& name : archived[k].defined) {
      if (!engine_only(name)) continue;
      e.folder_of[name] = kit.engine_libraries[k].folder;
      e.strong.insert(name);
    }
  }
  for (size_t k = 0; k < n; ++k) {
    for (const std::string& name : archived[k].weak)
      if (engine_only(name)) e.folder_of.emplace(name, kit.engine_libraries[k].folder);
  }
  return e;
}

std::vector<engine_call> engine_calls(const object_symbols& object, const engine_symbols& engine) {
  std::map<std::string, std::string> calls;  // demangled -> folder (a constructor's two names are one)
  for (const std::string& name : object.undefined) {
    const auto found = engine.folder_of.find(name);
    if (found != engine.folder_of.end()) calls.emplace(demangled(name), found->second);
  }
  for (const std::string& name : object.weak) {
    if (engine.strong.count(name)) calls.emplace(demangled(name), engine.folder_of.at(name));
  }
  std::vector<engine_call> result;
  for (const auto& [name, folder] : calls) result.push_back({name, folder});
  return result;
}

std::string engine_calls_text(const std::string& file, const std::vector<engine_call>& calls) {
  std::string names;
  const size_t shown = std::min<size_t>(calls.size(), 5);
  for (size_t k = 0; k < shown; ++k) {
    names += (k == 0 ? "" : k + 1 == shown && calls.size() == shown ? " and " : ", ") + calls[k].name +
             " (defined in " + calls[k].folder + "/)";
  }
  if (calls.size() > shown) names += " and " + std::to_string(calls.size() - shown) + " more";
  return "Your " + file + " uses " + names + ": " + (calls.size() == 1 ? "it is" : "they are") +
         " the kit's engine, not part of the student API (docs/students/README.md, \"What your code may use\"), "
         "even when declared by hand, so the tests that link your " + file +
         " earn nothing. Write this part yourself, with the student API.\n";
}

}  // namespace grader
