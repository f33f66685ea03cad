#include "reference_cache.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <iostream>
#include <mutex>

#include "common/atomic_file.h"
#include "common/content_hash.h"
#include "sandbox/driver_batch.h"
#include "common/job_pool.h"
#include "toolchain/precompiled_header.h"
#include "toolchain/symbols.h"
#include "common/temp_dir.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

// Bump when the layout or the way things are built changes: old entries are then ignored.
constexpr const char* cache_format = "grader reference cache 6";

// The header folders a submission's compile sees, in include order, by folder name: the
// assignment's and its upstream ones' (a2, a1), then the student API's (course, the wall).
std::vector<fs::path> header_source_dirs(const manifest& kit, const std::string& assignment) {
  std::vector<fs::path> dirs = kit.assignment(assignment).include_dirs;
  dirs.insert(dirs.end(), kit.student_api_dirs.begin(), kit.student_api_dirs.end());
  return dirs;
}

// The driver's sources: <a>_driver.cpp and the shared sources of grader/drivers/ (any .cpp that
// is not another assignment's driver).
std::vector<fs::path> driver_sources(const manifest& kit, const std::string& assignment) {
  const fs::path main = kit.drivers_dir() / (assignment + "_driver.cpp");
  if (!fs::exists(main))
    throw grader_fault("there is no driver for " + assignment + ": " + main.string() + " is missing");
  std::vector<fs::path> sources = {main};
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(kit.drivers_dir(), error)) {
    const std::string name = entry.path().filename().string();
    const bool is_driver = name.size() > 11 && name.compare(name.size() - 11, 11, "_driver.cpp") == 0;
    if (entry.path().extension() == ".cpp" && !is_driver) sources.push_back(entry.path());
  }
  std::sort(sources.begin() + 1, sources.end());
  return sources;
}

std::string object_key(const std::string& assignment, const std::string& file) { return assignment + "/" + file; }

// The hash of each regular file under `root`, by path relative to it: recorded when an entry is
// cached, compared before it is used.
nlohmann::json file_hashes(const fs::path& root, const std::vector<fs::path>& files) {
  nlohmann::json hashes = nlohmann::json::object();
  for (const fs::path& file : files) hashes[file.generic_string()] = content_hash().add_file(root / file).hex();
  return hashes;
}

// What no longer is as recorded: a file changed, missing, or not recorded (under root, when
// `every_file`, a file that is not in the record counts too). Empty when all is as it was.
std::vector<std::string> changed_files(const fs::path& root, const nlohmann::json& recorded, bool every_file) {
  std::vector<std::string> changed;
  if (!recorded.is_object()) return {root.string() + " (no record of its files)"};
  for (const auto& [name, hash] : recorded.items()) {
    if (!hash.is_string() || content_hash().add_file(root / name).hex() != hash.get<std::string>())
      changed.push_back((root / name).string());
  }
  if (every_file) {
    for (const fs::path& file : regular_files_under(root)) {
      if (!recorded.contains(file.generic_string())) changed.push_back((root / file).string());
    }
  }
  return changed;
}

void warn_changed(const std::vector<std::string>& changed, const std::string& what) {
  std::string names;
  for (size_t k = 0; k < changed.size() && k < 5; ++k) names += (k ? ", " : "") + changed[k];
  if (changed.size() > 5) names += " and " + std::to_string(changed.size() - 5) + " more";
  std::cerr << "grader: warning: the reference cache's " << names
            << " changed since it was cached (it does not match the hash recorded then); " << what << "\n";
}

// The entry's files that a grading uses as they are: the driver and the objects (the headers and
// precompiled headers are only read by compiles).
std::vector<fs::path> build_files(const reference_build& b) {
  std::vector<fs::path> files;
  if (!b.driver.empty()) files.push_back(b.driver);
  for (const auto& [key, object] : b.task_objects) files.push_back(object);
  for (const auto& [file, object] : b.stub_objects) files.push_back(object);
  for (const fs::path& object : b.common_objects) files.push_back(object);
  return files;
}

// Describes a finished build in `dir` for later processes (everything else is derived from the
// layout), with the hashes of the files a grading uses as they are.
nlohmann::json describe(const reference_build& b, const fs::path& dir) {
  nlohmann::json tasks = nlohmann::json::object();
  for (const auto& [key, object] : b.task_objects) tasks[key] = object.string();
  nlohmann::json common = nlohmann::json::array();
  for (const fs::path& object : b.common_objects) common.push_back(object.string());
  nlohmann::json stubs = nlohmann::json::object();
  for (const auto& [file, object] : b.stub_objects) stubs[file] = object.string();
  nlohmann::json pchs = nlohmann::json::array();
  for (const precompiled_header& p : b.headers.pchs) pchs.push_back({{"header", p.header}, {"includes", p.includes}});
  return {{"format", cache_format}, {"assignment", b.assignment},  {"hash", b.hash},
          {"tasks", tasks},         {"symbols", b.task_symbols},   {"stubs", stubs},
          {"common", common},       {"driver", b.driver.string()}, {"include_subdirs", b.headers.include_subdirs},
          {"pchs", pchs},           {"engine", b.engine},          {"files", file_hashes(dir, build_files(b))}};
}

// Paths recorded relative to the entry, so the folder can be renamed into place.
reference_build load(const fs::path& dir, const nlohmann::json& j, bool sanitize) {
  reference_build b;
  b.dir = dir;
  b.assignment = j.at("assignment");
  b.hash = j.at("hash");
  for (const auto& [key, object] : j.at("tasks").items()) b.task_objects[key] = dir / object.get<std::string>();
  for (const auto& object : j.at("common")) b.common_objects.push_back(dir / object.get<std::string>());
  b.task_symbols = j.at("symbols").get<std::map<std::string, std::set<std::string>>>();
  for (const auto& [file, object] : j.at("stubs").items()) b.stub_objects[file] = dir / object.get<std::string>();
  b.driver = dir / j.at("driver").get<std::string>();
  b.engine = j.at("engine").get<engine_symbols>();
  b.headers.dir = dir / "kit";
  b.headers.include_subdirs = j.at("include_subdirs").get<std::vector<std::string>>();
  for (const auto& p : j.at("pchs"))
    b.headers.pchs.push_back({p.at("header"), p.at("includes").get<std::vector<std::string>>()});
  b.sanitize = sanitize;
  return b;
}

class file_lock {
 public:
  explicit file_lock(const fs::path& file) : fd_(::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
    if (fd_ >= 0) ::flock(fd_, LOCK_EX);
  }
  ~file_lock() {
    if (fd_ >= 0) ::close(fd_);
  }

 private:
  int fd_;
};

std::mutex build_mutex;  // threads of one process; the lock file is for other processes

// Runs of grader processes that were killed: runs/.run-<pid>-<n> (and .run-<pid>-stale-<n>, a
// changed entry on its way out) whose process is gone.
void remove_abandoned_runs(const fs::path& runs) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(runs, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(".run-", 0) != 0) continue;
    const pid_t pid = pid_t(std::atol(name.c_str() + 5));
    if (pid <= 0 || pid == ::getpid() || ::kill(pid, 0) == 0 || errno == EPERM) continue;
    fs::remove_all(entry.path(), error);
  }
}

// kit/pch/: the common precompiled header, and a larger one for each set of kit headers that a
// stub of the assignment includes, when they read more than the common one and themselves (A2's
// rasterizers' a2.h, barycentric.h and rasterizer.h bring in the framework and OpenCV's core;
// inside_triangle.cpp's a2.h alone adds declarations only, not worth 100 MB and 8 s).
std::vector<precompiled_header> build_pchs(const kit_headers& headers, const manifest& kit, const std::string& a,
                                           const toolchain& tools, int jobs, std::ostream* log) {
  const fs::path dir = headers.dir / "pch";
  make_folder(dir);
  const auto kit_header = [&](const std::string& name) -> fs::path {
    for (const std::string& sub : headers.include_subdirs) {
      if (fs::exists(headers.dir / sub / name)) return headers.dir / sub / name;
    }
    return {};
  };
  std::vector<precompiled_header> pchs = {{"pch/kit_pch.h", {}}};
  std::set<std::vector<std::string>> seen;
  for (const task_file& task : kit.assignment(a).tasks) {
    std::vector<std::string> includes;
    for (const std::string& name : quoted_includes(kit.stub(a, task.file))) {
      if (!kit_header(name).empty()) includes.push_back(name);
    }
    if (includes.empty() || !seen.insert(includes).second) continue;
    pchs.push_back({"pch/kit_pch_" + std::to_string(pchs.size()) + ".h", includes});
  }
  for (const precompiled_header& p : pchs) write_file_atomic(headers.dir / p.header, pch_text(p.includes));
  const kit_headers plain{headers.dir, headers.include_subdirs, {}};
  const std::set<std::string> common = headers_read(tools, plain, headers.dir / pchs[0].header);
  std::vector<bool> worth(pchs.size(), true);
  parallel_for(pchs.size() - 1, jobs, [&](size_t k) {
    const precompiled_header& p = pchs[k + 1];
    std::set<std::string> more = headers_read(tools, plain, headers.dir / p.header);
    for (const std::string& file : common) more.erase(file);
    for (const std::string& name : p.includes) more.erase(kit_header(name).string());
    worth[k + 1] = !more.empty();
  });
  std::vector<precompiled_header> built;
  std::vector<build_step> steps(pchs.size());
  parallel_for(pchs.size(), jobs, [&](size_t k) {
    if (worth[k]) steps[k] = compile_pch(tools, plain, headers.dir / pchs[k].header);
  });
  for (size_t k = 0; k < pchs.size(); ++k) {
    if (!worth[k]) {
      fs::remove(headers.dir / pchs[k].header);
      continue;
    }
    if (steps[k].ok) {
      built.push_back(pchs[k]);
    } else if (log) {
      *log << "grader: no precompiled header " << pchs[k].header << " (compiles will be slower):\n" << steps[k].log;
    }
    if (k == 0 && !steps[k].ok) return {};  // the larger ones hold the common one
  }
  return built;
}

void build_into(const fs::path& dir, reference_build& b, const manifest& kit, const toolchain& tools, int jobs,
                const sandbox& box, std::ostream* log) {
  const std::string& a = b.assignment;
  // kit/: copies of the headers, and the precompiled header.
  b.headers.dir = dir / "kit";
  for (const fs::path& source : header_source_dirs(kit, a)) {
    const std::string sub = source.filename().string();
    b.headers.include_subdirs.push_back(sub);
    make_folder(b.headers.dir / sub);
    for (const auto& entry : fs::directory_iterator(source)) {
      if (entry.path().extension() == ".h" && entry.is_regular_file()) {
        fs::copy_file(entry.path(), b.headers.dir / sub / entry.path().filename());
      }
    }
  }
  if (log)
    *log << "grader: building the reference of " << a << " (once; cached in " << dir.parent_path().string() << ")\n";
  b.headers.pchs = build_pchs(b.headers, kit, a, tools, jobs, log);

  // The sources to compile, trusted: every linked task file's reference, the driver, fill_not_linked.
  struct job {
    fs::path source, object;
    std::vector<fs::path> includes;
    std::string key;  // task object key, "stub:<file>" for a stub, or empty for a common object
  };
  std::vector<job> jobs_list;
  for (const auto& [owner, task] : kit.linked_tasks(a)) {
    if (!kit.has_reference) break;
    const fs::path object = fs::path("obj") / owner / (task.file + ".o");
    jobs_list.push_back({kit.reference(owner, task.file), object, {}, object_key(owner, task.file)});
  }
  // The drivers are trusted: they see the engine's headers too, before the wall.
  std::vector<fs::path> driver_includes = {kit.drivers_dir(), kit.root / "grader"};
  driver_includes.insert(driver_includes.end(), kit.engine_include_dirs.begin(), kit.engine_include_dirs.end());
  for (const fs::path& source : driver_sources(kit, a)) {
    jobs_list.push_back(
        {source, fs::path("obj") / "driver" / (source.filename().string() + ".o"), driver_includes, ""});
  }
  for (const task_file& task : kit.assignment(a).tasks) {
    if (!kit.has_reference) break;  // in the kit, assignments/ holds the student's files, not stubs
    jobs_list.push_back(
        {kit.stub(a, task.file), fs::path("obj") / "stubs" / (task.file + ".o"), {}, "stub:" + task.file});
  }
  if (!kit.assignment(a).fills_triangles) {
    jobs_list.push_back(
        {kit.root / "framework" / "course" / "fill_not_linked.cpp", fs::path("obj") / "extra" / "fill_not_linked.o", {}, ""});
  }
  for (const job& j : jobs_list) make_folder((dir / j.object).parent_path());
  std::vector<build_step> steps(jobs_list.size());
  parallel_for(jobs_list.size(), jobs, [&](size_t i) {
    steps[i] = compile_trusted(tools, b.headers, jobs_list[i].source, jobs_list[i].includes, dir / jobs_list[i].object);
  });
  try {
    b.engine = read_engine_symbols(kit, tools, b.headers, dir / "probes", jobs, box);
  } catch (const std::exception& e) {
    throw grader_fault(e.what());
  }
  for (size_t i = 0; i < jobs_list.size(); ++i) {
    if (!steps[i].ok) {
      throw grader_fault("the grader's own source " + jobs_list[i].source.string() + " does not compile:\n" +
                         steps[i].log);
    }
    const std::string& key = jobs_list[i].key;
    if (key.empty()) {
      b.common_objects.push_back(jobs_list[i].object);
      continue;
    }
    // The reference and the stubs are written within the student API, as a student's file is.
    const object_symbols symbols = read_symbols(dir / jobs_list[i].object, box);
    const std::vector<engine_call> calls = engine_calls(symbols, b.engine);
    if (!calls.empty()) {
      throw grader_fault("the grader's own source " + jobs_list[i].source.string() + " calls into the engine: " +
                         engine_calls_text(jobs_list[i].source.filename().string(), calls));
    }
    if (key.rfind("stub:", 0) == 0) {
      b.stub_objects[key.substr(5)] = jobs_list[i].object;
    } else {
      b.task_objects[key] = jobs_list[i].object;
      b.task_symbols[key] = symbols.defined;
    }
  }
  if (!kit.has_reference) return;  // the student kit: no reference driver
  std::vector<fs::path> objects;
  for (const fs::path& o : b.common_objects) objects.push_back(dir / o);
  for (const auto& [key, o] : b.task_objects) objects.push_back(dir / o);
  make_folder(dir / "bin");
  b.driver = fs::path("bin") / "driver";
  const build_step linked = link_program(tools, objects, dir / b.driver, box);
  if (!linked.ok) throw grader_fault("the reference driver of " + a + " does not link:\n" + linked.log);
}

}  // namespace

std::string reference_hash(const manifest& kit, const std::string& assignment) {
  content_hash h;
  h.add(cache_format).add(assignment).add_file(kit.file);
  if (kit.has_reference) h.add_tree(kit.root / "reference");
  h.add_tree(kit.root / "framework").add_tree(kit.drivers_dir());
  for (const fs::path& dir : kit.assignment(assignment).include_dirs) {
    std::vector<fs::path> headers;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().extension() == ".h") headers.push_back(entry.path());
    }
    std::sort(headers.begin(), headers.end());
    for (const fs::path& header : headers) h.add(header.filename().string()).add_file(header);
  }
  if (kit.has_reference) {  // in the kit, the student's files: they are never part of the cache
    for (const task_file& task : kit.assignment(assignment).tasks)
      h.add(task.file).add_file(kit.stub(assignment, task.file));
  }
  h.add_file(kit.framework_archive);
  for (const engine_library& library : kit.engine_libraries) {
    h.add(library.folder);
    if (!library.archive.empty()) h.add_file(library.archive);
  }
  return h.hex();
}

reference_build prepare_reference(const manifest& kit, const toolchain& tools, const std::string& assignment, int jobs,
                                  const sandbox& box, std::ostream* log) {
  const std::string hash = reference_hash(kit, assignment);
  const fs::path base = kit.cache_dir() / assignment;
  const fs::path dir = base / hash;
  const auto finished = [&]() -> std::optional<reference_build> {
    std::error_code error;
    if (!fs::exists(dir / "build.json", error)) return std::nullopt;
    try {
      const nlohmann::json j = nlohmann::json::parse(read_file(dir / "build.json"));
      if (j.value("format", "") != cache_format) return std::nullopt;
      const std::vector<std::string> changed = changed_files(dir, j.value("files", nlohmann::json()), false);
      if (!changed.empty()) {
        warn_changed(changed, "building the reference again");
        return std::nullopt;
      }
      return load(dir, j, kit.sanitize);
    } catch (const std::exception&) {
      return std::nullopt;
    }
  };
  const auto in_kit = [&](reference_build b) {
    if (!kit.has_reference) b.shipped = kit.expected_dir(assignment);
    return b;
  };
  if (auto done = finished()) {
    remove_abandoned_runs(dir / "runs");
    return in_kit(*done);
  }

  std::lock_guard<std::mutex> in_process(build_mutex);
  make_folder(base);
  file_lock across_processes(base / ".lock");
  if (auto done = finished()) return in_kit(*done);

  const fs::path building = base / (hash + ".building-" + std::to_string(::getpid()));
  std::error_code error;
  fs::remove_all(building, error);
  make_folder(building);
  reference_build b;
  b.assignment = assignment;
  b.hash = hash;
  try {
    build_into(building, b, kit, tools, jobs, box, log);
  } catch (...) {
    fs::remove_all(building, error);
    throw;
  }
  make_folder(building / "runs");
  write_file_atomic(building / "build.json", describe(b, building).dump(2));
  fs::remove_all(dir, error);  // a damaged earlier attempt
  fs::rename(building, dir, error);
  if (error) throw grader_fault("cannot move the reference build into " + dir.string() + ": " + error.message());
  // Older entries of this assignment (and builds abandoned by killed processes) are dropped.
  for (const auto& entry : fs::directory_iterator(base, error)) {
    if (entry.is_directory() && entry.path() != dir) fs::remove_all(entry.path(), error);
  }
  auto done = finished();
  if (!done) throw grader_fault("the reference build in " + dir.string() + " cannot be read back");
  return in_kit(*done);
}

std::string run_key(const nlohmann::json& input) { return content_hash().add(input.dump()).hex(); }

namespace {

reference_run shipped_outputs(const reference_build& build, const nlohmann::json& input) {
  const std::string id = input.value("id", std::string("?"));
  reference_run result;
  result.out = build.shipped / id / run_key(input);
  std::error_code error;
  result.ok = fs::is_directory(result.out, error);
  if (!result.ok) {
    result.message = "the kit holds no expected outputs for this input of " + id + " (" + result.out.string() +
                     "): a public test file was changed or added after the kit was exported; only the instructor's "
                     "repository can make its expected outputs (grader export-kit)";
  }
  return result;
}

}  // namespace

reference_run reference_outputs(const reference_build& build, const nlohmann::json& input, double time_limit_s,
                                const sandbox& box) {
  return reference_outputs(build, std::vector<nlohmann::json>{input}, std::vector<double>{time_limit_s}, box).at(0);
}

std::vector<reference_run> reference_outputs(const reference_build& build, const std::vector<nlohmann::json>& inputs,
                                             const std::vector<double>& time_limits_s, const sandbox& box) {
  std::vector<reference_run> results(inputs.size());
  if (!build.shipped.empty()) {
    for (size_t k = 0; k < inputs.size(); ++k) results[k] = shipped_outputs(build, inputs[k]);
    return results;
  }
  static std::atomic<unsigned> counter{0};
  std::vector<batch_job> jobs;
  std::vector<size_t> missing;
  std::vector<fs::path> done(inputs.size());
  for (size_t k = 0; k < inputs.size(); ++k) {
    done[k] = build.dir / "runs" / run_key(inputs[k]);
    results[k].out = done[k] / "out";
    std::error_code error;
    if (fs::exists(done[k] / "outcome.json", error)) {
      nlohmann::json recorded;
      try {
        recorded = nlohmann::json::parse(read_file(done[k] / "outcome.json")).value("files", nlohmann::json());
      } catch (const std::exception&) {
      }
      const std::vector<std::string> changed = changed_files(results[k].out, recorded, true);
      if (changed.empty()) {
        results[k].ok = true;
        continue;
      }
      warn_changed(changed, "running the reference again on the input of " + inputs[k].value("id", std::string("?")));
      // Out of the way first (a rename), so that no reader finds it half removed.
      const fs::path stale = build.dir / "runs" / (".run-" + std::to_string(::getpid()) + "-stale-" + std::to_string(counter++));
      fs::rename(done[k], stale, error);
      fs::remove_all(stale, error);
    }
    jobs.push_back({std::to_string(jobs.size()), inputs[k], {time_limits_s.at(k), build.sanitize}});
    missing.push_back(k);
  }
  if (jobs.empty()) return results;
  const fs::path root = build.dir / "runs" / (".run-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::error_code error;
  fs::remove_all(root, error);
  const std::vector<driver_run> runs = run_driver_batch(build.driver, root, jobs, box);
  for (size_t j = 0; j < jobs.size(); ++j) {
    const size_t k = missing[j];
    const fs::path job = root / jobs[j].name;
    if (!runs[j].outcome.ok()) {
      results[k].message = "the reference driver " + runs[j].outcome.describe() + " on the input of " +
                           inputs[k].value("id", std::string("?")) + "\n" + trim_log(runs[j].outcome.err, 20, 3000);
      continue;
    }
    for (const char* captured : {"stdout", "stderr"}) fs::remove(job / captured, error);  // a batch's
    write_file_atomic(job / "outcome.json", nlohmann::json{{"wall_s", runs[j].outcome.wall_s},
                                                           {"cpu_s", runs[j].outcome.cpu_s},
                                                           {"files", file_hashes(job / "out", regular_files_under(job / "out"))}}
                                                .dump());
    fs::rename(job, done[k], error);  // fails when another process (or an equal input) finished it first
    results[k].ok = fs::exists(done[k] / "outcome.json");
    if (!results[k].ok) results[k].message = "cannot store the reference's outputs in " + done[k].string();
  }
  fs::remove_all(root, error);
  return results;
}

}  // namespace grader
