#include "student_build.h"

#include <algorithm>
#include <set>

#include "common/job_pool.h"
#include "common/temp_dir.h"
#include "intake.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

// The task files some test takes from the submission (all of them for a build test, and in the
// kit), sorted.
std::vector<std::string> needed_files(const grading_context& context) {
  const bool in_kit = !context.kit->has_reference;
  std::set<std::string> needed;
  for (const prepared_test& t : context.tests) {
    if (t.build || in_kit) {
      for (const task_file& task : context.assignment->tasks) needed.insert(task.file);
    } else {
      needed.insert(t.student_files.begin(), t.student_files.end());
    }
  }
  return {needed.begin(), needed.end()};
}

// The longest compiles first (the largest files), so that the last one does not start late.
std::vector<size_t> largest_first(const std::vector<std::string>& files, const fs::path& staging) {
  std::vector<size_t> order(files.size());
  for (size_t i = 0; i < files.size(); ++i) order[i] = i;
  const auto size_of = [&](size_t i) {
    std::error_code error;
    const std::uintmax_t size = fs::file_size(staging / files[i], error);
    return error ? 0 : size;
  };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return size_of(a) > size_of(b); });
  return order;
}

// Each compile gets its own writable folder: one file's compile cannot touch another's object.
void compile_own_files(student_build& b, const grading_context& context, const fs::path& staging, int jobs) {
  const std::vector<std::string> files = needed_files(context);
  std::vector<build_step> compiled(files.size());
  std::vector<object_symbols> symbols(files.size());
  std::vector<std::string> unread(files.size());
  const std::vector<size_t> order = largest_first(files, staging);
  parallel_for(files.size(), jobs, [&](size_t k) {
    const size_t i = order[k];
    const fs::path dir = b.objects / files[i];
    make_folder(dir);
    compiled[i] = compile_student(context.tools, context.reference.headers, staging, files[i], dir, *context.box);
    if (!compiled[i].ok) return;
    try {
      symbols[i] = read_symbols(b.object(files[i]), *context.box);
    } catch (const std::exception& e) {
      unread[i] = e.what();
    }
  });
  for (size_t i = 0; i < files.size(); ++i) {
    std::vector<engine_call> calls = engine_calls(symbols[i], context.reference.engine);
    if (!calls.empty()) b.engine_uses[files[i]] = std::move(calls);
    b.compiled[files[i]] = std::move(compiled[i]);
    b.symbols[files[i]] = std::move(symbols[i]);
    if (!unread[i].empty()) b.symbols_unread[files[i]] = unread[i];
  }
}

void log_own_files(student_build& b, std::string& log) {
  for (const auto& [file, why] : b.symbols_unread)
    log += "The grader could not read the symbol table of " + file + ": " + why + "\n";
  for (const auto& [file, calls] : b.engine_uses) log += engine_calls_text(file, calls);
  for (const auto& [file, step] : b.compiled) {
    if (!step.ok) {
      b.ok = false;
      log += file + " does not compile:\n" + step.log;
    } else if (!step.log.empty()) {
      log += file + " compiles, with warnings:\n" + step.log;
    }
  }
}

// The student kit links the student's own files of the upstream assignments too
// (assignments/<up>/, as the kit's apps do), compiled in the sandbox like the others.
std::vector<upstream_object> compile_upstream_files(const grading_context& context, const fs::path& work, int jobs) {
  const manifest& kit = *context.kit;
  const sandbox& box = *context.box;
  std::vector<upstream_object> upstream;
  std::map<std::string, fs::path> staged;
  for (const auto& [owner, task] : kit.linked_tasks(context.assignment->name)) {
    if (owner == context.assignment->name) continue;
    if (!staged.count(owner)) {
      const fs::path dir = work / "upstream" / owner;
      make_folder(dir / "src");
      make_folder(dir / "scratch");
      intake(kit.root / "assignments" / owner, kit, kit.assignment(owner), dir / "src", dir / "scratch", box);
      staged[owner] = dir;
    }
    upstream_object u;
    u.owner = owner;
    u.file = task.file;
    u.object = staged[owner] / "obj" / task.file;
    upstream.push_back(std::move(u));
  }
  parallel_for(upstream.size(), jobs, [&](size_t i) {
    upstream_object& u = upstream[i];
    make_folder(u.object);
    u.compiled = compile_student(context.tools, context.reference.headers, staged.at(u.owner) / "src", u.file, u.object, box);
    u.object /= u.file + ".o";
  });
  return upstream;
}

void log_kit_failures(student_build& b, std::string& log) {
  for (const auto& [file, step] : b.compiled) {
    if (!step.ok) b.kit_link_failures += "Your " + file + " does not compile:\n" + step.log;
  }
  for (const upstream_object& u : b.upstream) {
    if (u.compiled.ok) continue;
    b.ok = false;
    b.kit_link_failures += "Your " + u.owner + "/" + u.file + " does not compile:\n" + u.compiled.log;
    log += u.owner + "/" + u.file + " does not compile:\n" + u.compiled.log;
  }
}

}  // namespace

student_build build_student_files(const grading_context& context, const fs::path& staging, const fs::path& work,
                                  int jobs, std::string& build_log) {
  student_build b;
  b.objects = work / "obj";
  make_folder(b.objects);
  compile_own_files(b, context, staging, jobs);
  log_own_files(b, build_log);
  if (!context.kit->has_reference) {
    b.upstream = compile_upstream_files(context, work, jobs);
    log_kit_failures(b, build_log);
  }
  return b;
}

}  // namespace grader
