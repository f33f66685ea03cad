#include "link_plan.h"

#include <algorithm>

#include "common/job_pool.h"
#include "common/temp_dir.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

// The file's place among the assignment's task files (their number when it is none of them).
size_t task_index(const assignment_info& assignment, const std::string& file) {
  for (size_t k = 0; k < assignment.tasks.size(); ++k) {
    if (assignment.tasks[k].file == file) return k;
  }
  return assignment.tasks.size();
}

// Whether `calls` names a symbol that the reference's `file` defines.
bool names_symbol_of(const grading_context& context, const object_symbols& calls, const std::string& file) {
  const auto defined = context.reference.task_symbols.find(context.assignment->name + "/" + file);
  if (defined == context.reference.task_symbols.end()) return false;
  bool uses = false;
  for (const std::string& symbol : defined->second) uses = uses || calls.named.count(symbol) > 0;
  return uses;
}

// The task files the variant's student files call into, beyond those it names (link_plan.h).
void add_siblings(variant& v, const grading_context& context, const student_build& build) {
  const assignment_info& assignment = *context.assignment;
  std::vector<std::string> student_side = v.files;
  for (size_t k = 0; k < student_side.size(); ++k) {
    const std::string caller = student_side[k];
    const auto unread = build.symbols_unread.find(caller);
    if (unread != build.symbols_unread.end()) {
      v.unlinkable = "The grader could not read the symbol table of your " + caller + " (" + unread->second +
                     "), so it cannot tell which task files it calls into, and this test could not run.\n";
      return;
    }
    for (const task_file& task : assignment.tasks) {
      if (task_index(assignment, task.file) <= task_index(assignment, caller)) continue;  // upstream (or itself): the reference's is fair
      if (std::find(student_side.begin(), student_side.end(), task.file) != student_side.end()) continue;
      if (v.own_siblings.count(task.file)) continue;
      if (!names_symbol_of(context, build.symbols.at(caller), task.file)) continue;
      const auto compiled = build.compiled.find(task.file);
      const bool usable = compiled != build.compiled.end() && compiled->second.ok;
      v.own_siblings[task.file] = usable;
      v.note += "Note: your " + caller + " calls into " + task.file + ", which this test does not grade, so " +
                (usable ? "your own " + task.file : "the untouched stub of " + task.file + " (yours does not compile)") +
                " was linked, not the reference's.\n";
      if (usable) student_side.push_back(task.file);
    }
  }
}

// A variant that would link a student file calling into the engine (engine_calls.h) is not
// linked: its tests earn nothing, saying which names.
void refuse_engine_calls(variant& v, const student_build& build) {
  std::vector<std::string> linked = v.files;
  for (const auto& [file, own] : v.own_siblings)
    if (own) linked.push_back(file);
  for (const std::string& file : linked) {
    const auto uses = build.engine_uses.find(file);
    if (uses != build.engine_uses.end()) v.unlinkable += engine_calls_text(file, uses->second);
  }
}

// The objects a variant's driver links: the driver's, the kit's upstream ones, and per task file
// the student's, the stub's or the reference's.
std::vector<fs::path> link_inputs(const variant& v, const grading_context& context, const student_build& build) {
  const bool in_kit = !context.kit->has_reference;
  std::vector<fs::path> inputs = context.reference.common_objects;
  for (const upstream_object& u : build.upstream) inputs.push_back(u.object);
  for (const auto& [owner, task] : context.kit->linked_tasks(context.assignment->name)) {
    const bool own = owner == context.assignment->name;
    if (in_kit) {
      if (own) inputs.push_back(build.object(task.file));
      continue;
    }
    const bool named = own && std::find(v.files.begin(), v.files.end(), task.file) != v.files.end();
    const auto sibling = own ? v.own_siblings.find(task.file) : v.own_siblings.end();
    if (named || (sibling != v.own_siblings.end() && sibling->second)) {
      inputs.push_back(build.object(task.file));
    } else if (sibling != v.own_siblings.end()) {
      inputs.push_back(context.reference.stub_objects.at(task.file));
    } else {
      inputs.push_back(context.reference.task_objects.at(owner + "/" + task.file));
    }
  }
  return inputs;
}

}  // namespace

std::string files_text(const std::vector<std::string>& files, const std::string& separator) {
  std::string text;
  for (const std::string& file : files) text += (text.empty() ? "" : separator) + file;
  return text;
}

link_plan plan_variants(const grading_context& context, const student_build& build) {
  const bool in_kit = !context.kit->has_reference;
  link_plan plan;
  for (const prepared_test& t : context.tests) {
    if (t.build || plan.variant_of.count(t.student_files)) continue;
    variant v;
    v.files = t.student_files;
    for (const std::string& f : v.files) v.compiled = v.compiled && build.compiled.at(f).ok;
    if (in_kit) {
      v.compiled = v.compiled && build.kit_link_failures.empty();
    } else if (v.compiled) {
      add_siblings(v, context, build);
    }
    if (v.compiled && v.unlinkable.empty()) refuse_engine_calls(v, build);
    plan.variant_of[t.student_files] = plan.variants.size();
    plan.variants.push_back(std::move(v));
  }
  return plan;
}

bool link_variants(link_plan& plan, const grading_context& context, const student_build& build, const fs::path& work,
                   int jobs, std::string& build_log) {
  const bool in_kit = !context.kit->has_reference;
  parallel_for(plan.variants.size(), jobs, [&](size_t i) {
    variant& v = plan.variants[i];
    if (!v.compiled || !v.unlinkable.empty()) return;
    if (v.files.empty() && !in_kit) {
      v.binary = context.reference.driver;
      v.linked.ok = true;
      return;
    }
    const fs::path dir = work / ("variant-" + std::to_string(i));
    make_folder(dir);
    v.binary = dir / "driver";
    v.linked = link_program(context.tools, link_inputs(v, context, build), v.binary, *context.box);
  });
  bool all_linked = true;
  for (const variant& v : plan.variants) {
    if (v.compiled && v.unlinkable.empty() && !v.linked.ok) {
      all_linked = false;
      build_log += "The driver does not link with " + files_text(v.files) + ":\n" + v.linked.log;
    }
  }
  return all_linked;
}

std::optional<std::string> why_not_run(const variant& v, const student_build& build, bool in_kit) {
  if (!v.compiled) {
    std::string text;
    for (const std::string& f : v.files) {
      const build_step& step = build.compiled.at(f);
      const auto why = build.not_gradable.find(f);
      if (why != build.not_gradable.end()) {
        text += why->second;
      } else if (!step.ok) {
        text += "Your " + f + " does not compile, so this test could not run:\n" + step.log;
      }
    }
    if (text.empty() && in_kit) {
      text = "This test could not run: the kit links your own files for the tasks a test does not name (the "
             "grader links the reference's), and one of them does not compile.\n" + build.kit_link_failures;
    }
    return text;
  }
  if (!v.unlinkable.empty()) return v.unlinkable;
  if (!v.linked.ok) {
    return "The test's driver could not be linked with your " + files_text(v.files) +
           ", so this test could not run:\n" + v.linked.log;
  }
  return std::nullopt;
}

}  // namespace grader
