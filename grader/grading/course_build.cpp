#include "course_build.h"

#include <set>

#include "common/job_pool.h"
#include "common/temp_dir.h"
#include "course_layout.h"
#include "toolchain/extract_functions.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

struct compiled_source {
  build_step step;
  fs::path object;
  object_symbols symbols;
  std::string unread;  // why its symbols could not be read
};

// The course's sources the tasks need, each compiled once (a missing one does not compile).
std::map<std::string, compiled_source> compile_sources(const grading_context& context, const fs::path& staging,
                                                       const fs::path& work, int jobs) {
  std::set<std::string> names;
  for (const course_task& task : course_tasks_of(context.assignment->name).graded) names.insert(task.source);
  const std::vector<std::string> sources(names.begin(), names.end());
  std::vector<compiled_source> compiled(sources.size());
  parallel_for(sources.size(), jobs, [&](size_t i) {
    compiled_source& c = compiled[i];
    if (!fs::exists(staging / sources[i])) {
      c.step.log = "The submission holds no " + sources[i] + " of the course's layout.\n";
      return;
    }
    const fs::path dir = work / "course" / sources[i];
    make_folder(dir);
    c.step = compile_student(context.tools, context.reference.headers, staging, sources[i], dir, *context.box,
                             extraction_flags());
    c.object = dir / (sources[i] + ".o");
    if (!c.step.ok) return;
    try {
      c.symbols = read_symbols(c.object, *context.box);
    } catch (const std::exception& e) {
      c.unread = e.what();
    }
  });
  std::map<std::string, compiled_source> by_name;
  for (size_t i = 0; i < sources.size(); ++i) by_name[sources[i]] = std::move(compiled[i]);
  return by_name;
}

// The source's definitions named `name` with other parameters than the course's, as written.
std::vector<std::string> other_signatures(const object_symbols& symbols, const std::string& name) {
  std::vector<std::string> found;
  for (const std::string& mangled : symbols.defined) {
    const std::string text = demangled(mangled);
    if (text.rfind(name + "(", 0) == 0) found.push_back(text);
  }
  return found;
}

// What the tests of a task say when its function cannot be graded.
void not_gradable(student_build& b, const std::string& task_file, const std::string& why) {
  b.compiled[task_file].ok = false;
  b.compiled[task_file].log = why;
  b.not_gradable[task_file] = why;
}

// One task's function into its task file's object, with its symbols, or why it cannot be.
void extract_task(student_build& b, const grading_context& context, const course_task& task,
                  const compiled_source& source, build_step& step, object_symbols& symbols, std::string& why) {
  const auto reference = context.reference.task_symbols.find(context.assignment->name + "/" + task.task_file);
  std::set<std::string> keep;
  if (reference != context.reference.task_symbols.end()) {
    for (const std::string& name : reference->second)
      if (source.symbols.defined.count(name)) keep.insert(name);
  }
  if (keep.empty()) {
    why = "Your " + task.source + " defines no " + task.function + ", the function this test grades, so it scores 0.";
    const std::vector<std::string> others = other_signatures(source.symbols, task.name);
    for (const std::string& other : others) why += " Yours, " + other + ", takes other parameters.";
    why += "\n";
    return;
  }
  const fs::path dir = b.objects / task.task_file;
  make_folder(dir);
  step = extract_functions(source.object, keep, b.object(task.task_file), *context.box);
  if (!step.ok) {
    why = "The grader could not take " + task.name + " out of your " + task.source + ":\n" + step.log;
    return;
  }
  try {
    symbols = read_symbols(b.object(task.task_file), *context.box);
  } catch (const std::exception& e) {
    why = "The grader could not read the symbol table of " + task.name + " taken out of your " + task.source + ": " +
          e.what() + "\n";
  }
}

// Why an extracted function cannot be linked with the kit's objects: a call into the engine
// (toolchain/engine_calls.h: its tests earn nothing, as in the kit's layout, the feedback naming
// the function rather than the kit's task file), or, short of that, into the student's own
// classes, which the kit's of the same names would stand in for. Empty when it can.
std::string why_not_linked(const grading_context& context, const course_task& task, const object_symbols& symbols,
                           std::string& build_log) {
  const std::vector<engine_call> calls = engine_calls(symbols, context.reference.engine);
  if (!calls.empty()) {
    const std::string text = engine_calls_text(task.name + " (" + task.source + ")", calls);
    build_log += text;
    return text;
  }
  const std::vector<std::string> own = own_class_references(symbols);
  if (own.empty()) return "";
  std::string names;
  for (const std::string& name : own) names += (names.empty() ? "" : ", ") + name;
  return "Your " + task.name + " calls " + names + ", of your own classes, which " + task.source +
         " does not define: in the course layout a task's function is graded alone, with the kit's classes "
         "(which bear the same names), so this test could not run. Keep the function free of the "
         "rasterizer's and the triangle's members.\n";
}

}  // namespace

student_build build_course_files(const grading_context& context, const fs::path& staging, const fs::path& work,
                                 int jobs, std::string& build_log) {
  student_build b;
  b.objects = work / "obj";
  make_folder(b.objects);
  const course_tasks& tasks = course_tasks_of(context.assignment->name);
  const std::map<std::string, compiled_source> sources = compile_sources(context, staging, work, jobs);
  for (const auto& [name, source] : sources) {
    if (!source.step.ok) {
      b.ok = false;
      build_log += name + " does not compile:\n" + source.step.log;
    } else if (!source.step.log.empty()) {
      build_log += name + " compiles, with warnings:\n" + source.step.log;
    }
    if (!source.unread.empty()) build_log += "The grader could not read the symbol table of " + name + ": " + source.unread + "\n";
  }
  std::vector<build_step> steps(tasks.graded.size());
  std::vector<object_symbols> symbols(tasks.graded.size());
  std::vector<std::string> why(tasks.graded.size());
  parallel_for(tasks.graded.size(), jobs, [&](size_t i) {
    const course_task& task = tasks.graded[i];
    const compiled_source& source = sources.at(task.source);
    if (!source.step.ok) {
      why[i] = "Your " + task.source + " does not compile, so this test could not run:\n" + source.step.log;
    } else if (!source.unread.empty()) {
      why[i] = "The grader could not read the symbol table of your " + task.source + " (" + source.unread +
               "), so this test could not run.\n";
    } else {
      extract_task(b, context, task, source, steps[i], symbols[i], why[i]);
    }
  });
  for (size_t i = 0; i < tasks.graded.size(); ++i) {
    const std::string& file = tasks.graded[i].task_file;
    if (!why[i].empty()) {
      not_gradable(b, file, why[i]);
      continue;
    }
    const std::string refused = why_not_linked(context, tasks.graded[i], symbols[i], build_log);
    if (!refused.empty()) {
      not_gradable(b, file, refused);
      continue;
    }
    b.compiled[file] = steps[i];
    b.symbols[file] = std::move(symbols[i]);
  }
  for (const auto& [file, reason] : tasks.not_graded) not_gradable(b, file, reason + "\n");
  for (const task_file& task : context.assignment->tasks) {
    if (!b.compiled.count(task.file))
      not_gradable(b, task.file, "Task " + task.id + " (" + task.file + ") is not read from the course's files.\n");
  }
  return b;
}

}  // namespace grader
