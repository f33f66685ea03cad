#include "grade.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <set>

#include "sandbox/driver_batch.h"
#include "intake.h"
#include "common/job_pool.h"
#include "toolchain/symbols.h"
#include "common/temp_dir.h"
#include "results/scoring.h"
#include "zip_archive.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

using clock = std::chrono::steady_clock;

double seconds_since(clock::time_point start) { return std::chrono::duration<double>(clock::now() - start).count(); }

// The assignment's own task files a test takes from the submission; tasks of upstream
// assignments always come from the reference.
std::vector<std::string> student_files_of(const test_spec& test, const manifest& kit, const assignment_info& a) {
  std::vector<std::string> files;
  for (const std::string& id : test.tasks) {
    bool known = false;
    for (const task_file& task : a.tasks) {
      if (task.id == id) {
        files.push_back(task.file);
        known = true;
      }
    }
    for (const auto& [owner, task] : kit.linked_tasks(a.name)) known = known || task.id == id;
    if (!known) {
      throw spec_error(test.file.string() + ": \"tasks\": " + id + " is not a task of " + a.name +
                       " or of an assignment it builds on");
    }
  }
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  return files;
}

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : separator) + item;
  return text;
}

std::string excerpt(const std::string& text, size_t max_bytes, bool truncated) {
  if (text.empty()) return "";
  std::string cut = text.size() > max_bytes ? text.substr(0, max_bytes) : text;
  if (truncated || text.size() > max_bytes) cut += "\n... (cut)";
  return cut;
}

// A test's result from its run: what went wrong in it, or the comparison of its outputs in `out`.
// `note` says which of the student's files the variant linked beyond those the test names.
test_result scored_run(const prepared_test& t, const driver_run& run, const fs::path& out, const std::string& note,
                       const fs::path& image_dir) {
  if (run.outcome.what == sandbox_outcome::kind::not_started) {
    throw grader_fault("the test " + t.spec.id + " could not be run: " + run.outcome.describe());
  }
  if (!run.outcome.ok()) {
    test_result r = failed_test(t.spec, "Your code " + run.outcome.sentence() + (note.empty() ? "" : "\n" + note));
    if (!run.outcome.err.empty()) {
      r.output += "\nIt wrote to stderr:\n" + excerpt(run.outcome.err, 2000, run.outcome.err_truncated);
    }
    if (!run.outcome.out.empty()) {
      r.output += "\nIt wrote to stdout:\n" + excerpt(run.outcome.out, 1000, run.outcome.out_truncated);
    }
    r.wall_s = run.outcome.wall_s;
    r.cpu_s = run.outcome.cpu_s;
    return r;
  }
  evaluation e;
  try {
    // No pictures of a hidden test: its expected image is what it hides (the report shows none of
    // its feedback, results.json carries no images, and out/images may be handed on).
    const fs::path pictures = t.spec.visibility == visibility::hidden ? fs::path() : image_dir;
    e = evaluate(t.spec, out, t.expected, t.mistakes, t.mistake_outs, pictures);
  } catch (const std::exception& error) {
    e.fraction = 0;
    e.message = std::string("The grader could not evaluate this test's outputs: ") + error.what();
  }
  test_result r = scored_test(t.spec, e);
  r.wall_s = run.outcome.wall_s;
  r.cpu_s = run.outcome.cpu_s;
  if (e.mistake) {
    for (const mistake_model& m : t.mistakes) {
      if (m.id == *e.mistake && r.output.find(m.description) == std::string::npos) {
        r.output += (r.output.empty() ? "" : "\n") + std::string("Classic mistake recognised: ") + m.description;
      }
    }
  }
  if (!run.notes.empty()) r.output += "\n" + run.notes;
  if (!note.empty()) r.output += "\n" + note;
  return r;
}

}  // namespace

std::vector<test_spec> load_assignment_tests(const manifest& kit, const std::string& assignment,
                                             const std::vector<fs::path>& extra_test_dirs) {
  std::vector<fs::path> dirs;
  if (fs::is_directory(kit.tests_dir(assignment))) dirs.push_back(kit.tests_dir(assignment));
  dirs.insert(dirs.end(), extra_test_dirs.begin(), extra_test_dirs.end());
  return load_tests(dirs, assignment);
}

grading_context prepare_grading(const manifest& kit, const std::string& assignment,
                                const std::vector<fs::path>& extra_test_dirs, int jobs, const sandbox& box,
                                std::ostream* log, const test_filter& selected) {
  grading_context context;
  context.kit = &kit;
  context.assignment = &kit.assignment(assignment);
  context.box = &box;
  context.tools = make_toolchain(kit);

  std::vector<test_spec> specs = load_assignment_tests(kit, assignment, extra_test_dirs);
  if (specs.empty())
    throw spec_error("no tests for " + assignment + " (looked in " + kit.tests_dir(assignment).string() + ")");
  if (selected) {
    specs.erase(std::remove_if(specs.begin(), specs.end(), [&](const test_spec& t) { return !selected(t); }), specs.end());
    if (specs.empty()) throw spec_error("no test of " + assignment + " is selected");
  }

  context.reference = prepare_reference(kit, context.tools, assignment, jobs, box, log);
  for (const test_spec& spec : specs) {
    prepared_test t;
    t.spec = spec;
    t.build = is_build_test(spec);
    t.student_files = student_files_of(spec, kit, *context.assignment);
    if (!t.build) t.mistakes = mistakes_for(spec);
    t.mistake_outs.resize(t.mistakes.size());
    context.tests.push_back(std::move(t));
  }

  // The reference's outputs: one run per test input and per mistake model with an input.
  struct run {
    size_t test;
    int mistake;  // -1: the test's own input
  };
  std::vector<run> runs;
  for (size_t i = 0; i < context.tests.size(); ++i) {
    if (context.tests[i].build) continue;
    runs.push_back({i, -1});
    for (size_t m = 0; m < context.tests[i].mistakes.size(); ++m) {
      if (!context.tests[i].mistakes[m].input.is_null()) runs.push_back({i, int(m)});
    }
  }
  // In `jobs` batches: the k-th run in batch k % jobs.
  std::vector<reference_run> results(runs.size());
  const size_t batches = std::min(runs.size(), size_t(std::max(jobs, 1)));
  parallel_for(batches, jobs, [&](size_t b) {
    std::vector<nlohmann::json> inputs;
    std::vector<double> limits;
    for (size_t k = b; k < runs.size(); k += batches) {
      const prepared_test& t = context.tests[runs[k].test];
      const nlohmann::json& input = runs[k].mistake < 0 ? t.spec.input : t.mistakes[size_t(runs[k].mistake)].input;
      inputs.push_back(driver_input(input, t.spec.id));
      limits.push_back(t.spec.time_limit_s);
    }
    const std::vector<reference_run> done = reference_outputs(context.reference, inputs, limits, box);
    for (size_t k = b, j = 0; k < runs.size(); k += batches, ++j) results[k] = done[j];
  });
  std::vector<std::vector<bool>> keep(context.tests.size());
  for (size_t i = 0; i < context.tests.size(); ++i) keep[i].assign(context.tests[i].mistakes.size(), true);
  for (size_t k = 0; k < runs.size(); ++k) {
    prepared_test& t = context.tests[runs[k].test];
    if (runs[k].mistake < 0) {
      if (!results[k].ok) throw grader_fault("test " + t.spec.file.string() + ": " + results[k].message);
      t.expected = results[k].out;
    } else if (results[k].ok) {
      t.mistake_outs[size_t(runs[k].mistake)] = results[k].out;
    } else {
      keep[runs[k].test][size_t(runs[k].mistake)] = false;
      if (log)
        *log << "grader: mistake model " << t.mistakes[size_t(runs[k].mistake)].id << " of " << t.spec.id
             << " left out: " << results[k].message << "\n";
    }
  }
  for (size_t i = 0; i < context.tests.size(); ++i) {
    prepared_test& t = context.tests[i];
    std::vector<mistake_model> models;
    std::vector<fs::path> outs;
    for (size_t m = 0; m < t.mistakes.size(); ++m) {
      if (!keep[i][m]) continue;
      models.push_back(t.mistakes[m]);
      outs.push_back(t.mistake_outs[m]);
    }
    t.mistakes = std::move(models);
    t.mistake_outs = std::move(outs);
  }
  return context;
}

grading_result grade_submission(const grading_context& context, const fs::path& submission, const std::string& label,
                                const fs::path& image_dir, const fs::path& work_base, int jobs) {
  const auto start = clock::now();
  const manifest& kit = *context.kit;
  const assignment_info& assignment = *context.assignment;
  const sandbox& box = *context.box;
  grading_result result;
  result.assignment = assignment.name;
  result.submission = label;
  result.sandbox = box.mode_name();
  result.sandbox_limits = sandbox::limits_name();

  temp_dir work(work_base, "grade-");
  const fs::path staging = work.path() / "src";
  const fs::path scratch = work.path() / "scratch";
  make_folder(staging);
  make_folder(scratch);
  staged_submission staged;
  try {
    staged = intake(submission, kit, assignment, staging, scratch, box);
  } catch (const submission_error& e) {
    result.unreadable = e.what();
    result.build_log = "The submission could not be read: " + result.unreadable;
    for (const prepared_test& t : context.tests) result.tests.push_back(failed_test(t.spec, result.build_log));
    result.execution_time = seconds_since(start);
    return result;
  }
  const double intake_s = seconds_since(start);
  result.unknown_files = staged.unknown_files;
  result.missing_files = staged.missing_files;
  for (const std::string& note : staged.notes) result.build_log += "Submission: " + note + "\n";

  // The student's objects, compiled in the sandbox: the files some test takes from them (all of
  // them when a build test asks whether the whole submission builds, and in the student kit, which
  // has no reference to link for the tasks a test does not name).
  const bool in_kit = !kit.has_reference;
  std::set<std::string> needed;
  for (const prepared_test& t : context.tests) {
    if (t.build || in_kit) {
      for (const task_file& task : assignment.tasks) needed.insert(task.file);
    } else {
      needed.insert(t.student_files.begin(), t.student_files.end());
    }
  }
  const std::vector<std::string> files(needed.begin(), needed.end());
  const fs::path objects = work.path() / "obj";
  make_folder(objects);
  std::vector<build_step> compiled(files.size());
  // Each compile gets its own writable folder: one file's compile cannot touch another's object.
  const auto object_dir = [&](const std::string& file) { return objects / file; };
  std::vector<object_symbols> symbols(files.size());
  std::vector<std::string> symbols_unread(files.size());  // why a file's symbols could not be read
  // The longest compiles first (the largest files), so that the last one does not start late.
  std::vector<size_t> by_size(files.size());
  for (size_t i = 0; i < files.size(); ++i) by_size[i] = i;
  const auto size_of = [&](size_t i) {
    std::error_code error;
    const std::uintmax_t size = fs::file_size(staging / files[i], error);
    return error ? 0 : size;
  };
  std::stable_sort(by_size.begin(), by_size.end(), [&](size_t a, size_t b) { return size_of(a) > size_of(b); });
  parallel_for(files.size(), jobs, [&](size_t k) {
    const size_t i = by_size[k];
    make_folder(object_dir(files[i]));
    compiled[i] =
        compile_student(context.tools, context.reference.headers, staging, files[i], object_dir(files[i]), box);
    if (!compiled[i].ok || in_kit) return;  // the kit links the student's files for every task
    try {
      symbols[i] = read_symbols(object_dir(files[i]) / (files[i] + ".o"), box);
    } catch (const std::exception& e) {
      symbols_unread[i] = e.what();
    }
  });
  const double compiled_s = seconds_since(start);
  std::map<std::string, const build_step*> compile_of;
  std::map<std::string, const object_symbols*> symbols_of;
  std::map<std::string, std::string> symbols_unread_of;
  for (size_t i = 0; i < files.size(); ++i) {
    symbols_of[files[i]] = &symbols[i];
    if (symbols_unread[i].empty()) continue;
    symbols_unread_of[files[i]] = symbols_unread[i];
    result.build_log += "The grader could not read the symbol table of " + files[i] + ": " + symbols_unread[i] + "\n";
  }
  bool build_ok = true;
  for (size_t i = 0; i < files.size(); ++i) {
    compile_of[files[i]] = &compiled[i];
    if (!compiled[i].ok) {
      build_ok = false;
      result.build_log += files[i] + " does not compile:\n" + compiled[i].log;
    } else if (!compiled[i].log.empty()) {
      result.build_log += files[i] + " compiles, with warnings:\n" + compiled[i].log;
    }
  }

  // The student kit links the student's own files of the upstream assignments too
  // (assignments/<up>/, as the kit's apps do), compiled in the sandbox like the others.
  struct upstream_file {
    std::string owner, file;
    build_step compiled;
    fs::path object;
  };
  std::vector<upstream_file> upstream;
  if (in_kit) {
    std::map<std::string, fs::path> staged_upstream;
    for (const auto& [owner, task] : kit.linked_tasks(assignment.name)) {
      if (owner == assignment.name) continue;
      if (!staged_upstream.count(owner)) {
        const fs::path dir = work.path() / "upstream" / owner;
        make_folder(dir / "src");
        make_folder(dir / "scratch");
        intake(kit.root / "assignments" / owner, kit, kit.assignment(owner), dir / "src", dir / "scratch", box);
        staged_upstream[owner] = dir;
      }
      upstream_file u;
      u.owner = owner;
      u.file = task.file;
      u.object = staged_upstream[owner] / "obj" / task.file;
      upstream.push_back(std::move(u));
    }
    parallel_for(upstream.size(), jobs, [&](size_t i) {
      upstream_file& u = upstream[i];
      make_folder(u.object);
      u.compiled =
          compile_student(context.tools, context.reference.headers, staged_upstream.at(u.owner) / "src", u.file, u.object, box);
      u.object /= u.file + ".o";
    });
  }
  // In the kit: the task files a variant links that the student's tests do not name, when one of
  // them does not compile (every test then fails, saying so).
  std::string kit_link_failures;
  for (size_t i = 0; in_kit && i < files.size(); ++i) {
    if (!compiled[i].ok) kit_link_failures += "Your " + files[i] + " does not compile:\n" + compiled[i].log;
  }
  for (const upstream_file& u : upstream) {
    if (!u.compiled.ok) {
      build_ok = false;
      kit_link_failures += "Your " + u.owner + "/" + u.file + " does not compile:\n" + u.compiled.log;
      result.build_log += u.owner + "/" + u.file + " does not compile:\n" + u.compiled.log;
    }
  }

  // One driver per variant: the set of task files taken from the student.
  struct variant {
    std::vector<std::string> files;            // named by its tests: the student's
    std::map<std::string, bool> own_siblings;  // other task files from the submission (true) or the stub (false)
    std::string note;                          // why, for the feedback
    std::string unlinkable;                    // why it was not linked (a symbol table that could not be read)
    fs::path binary;
    build_step linked;
    bool compiled = true;
  };
  // A task file a test does not name comes from the reference, except when a student file of the
  // variant names one of its symbols and it is not upstream of that file (an earlier task of the
  // assignment, or another assignment's): then the student's own file is linked (the stub when it
  // does not compile). Any name counts, whatever its binding: a call, a weak declaration, an asm
  // reference, a weak copy of the function (symbols.h). So calling the reference's
  // rasterize_triangle_msaa from rasterize_triangle earns nothing. A student file whose symbol
  // table could not be read in full is not linked at all: its variant's tests fail, saying why.
  const auto index_of = [&](const std::string& file) {
    for (size_t k = 0; k < assignment.tasks.size(); ++k) {
      if (assignment.tasks[k].file == file) return k;
    }
    return assignment.tasks.size();
  };
  const auto add_siblings = [&](variant& v) {
    std::vector<std::string> student_side = v.files;
    for (size_t k = 0; k < student_side.size(); ++k) {
      const std::string caller = student_side[k];
      const auto unread = symbols_unread_of.find(caller);
      if (unread != symbols_unread_of.end()) {
        v.unlinkable = "The grader could not read the symbol table of your " + caller + " (" + unread->second +
                       "), so it cannot tell which task files it calls into, and this test could not run.\n";
        return;
      }
      const object_symbols& calls = *symbols_of.at(caller);
      for (const task_file& task : assignment.tasks) {
        if (index_of(task.file) <= index_of(caller)) continue;  // upstream (or itself): the reference's is fair
        if (std::find(student_side.begin(), student_side.end(), task.file) != student_side.end()) continue;
        if (v.own_siblings.count(task.file)) continue;
        const auto defined = context.reference.task_symbols.find(assignment.name + "/" + task.file);
        if (defined == context.reference.task_symbols.end()) continue;
        bool uses = false;
        for (const std::string& symbol : defined->second) uses = uses || calls.named.count(symbol) > 0;
        if (!uses) continue;
        const auto compiled_it = compile_of.find(task.file);
        const bool usable = compiled_it != compile_of.end() && compiled_it->second->ok;
        v.own_siblings[task.file] = usable;
        v.note +=
            "Note: your " + caller + " calls into " + task.file + ", which this test does not grade, so " +
            (usable ? "your own " + task.file : "the untouched stub of " + task.file + " (yours does not compile)") +
            " was linked, not the reference's.\n";
        if (usable) student_side.push_back(task.file);
      }
    }
  };
  std::map<std::vector<std::string>, size_t> variant_of;
  std::vector<variant> variants;
  for (const prepared_test& t : context.tests) {
    if (t.build || variant_of.count(t.student_files)) continue;
    variant v;
    v.files = t.student_files;
    for (const std::string& f : v.files) v.compiled = v.compiled && compile_of.at(f)->ok;
    if (in_kit) {
      v.compiled = v.compiled && kit_link_failures.empty();
    } else if (v.compiled) {
      add_siblings(v);
    }
    variant_of[t.student_files] = variants.size();
    variants.push_back(std::move(v));
  }
  parallel_for(variants.size(), jobs, [&](size_t i) {
    variant& v = variants[i];
    if (!v.compiled || !v.unlinkable.empty()) return;
    if (v.files.empty() && !in_kit) {
      v.binary = context.reference.driver;
      v.linked.ok = true;
      return;
    }
    std::vector<fs::path> inputs = context.reference.common_objects;
    for (const upstream_file& u : upstream) inputs.push_back(u.object);
    for (const auto& [owner, task] : kit.linked_tasks(assignment.name)) {
      const bool own = owner == assignment.name;
      if (in_kit) {
        if (own) inputs.push_back(object_dir(task.file) / (task.file + ".o"));
        continue;
      }
      const bool named = own && std::find(v.files.begin(), v.files.end(), task.file) != v.files.end();
      const auto sibling = own ? v.own_siblings.find(task.file) : v.own_siblings.end();
      if (named || (sibling != v.own_siblings.end() && sibling->second)) {
        inputs.push_back(object_dir(task.file) / (task.file + ".o"));
      } else if (sibling != v.own_siblings.end()) {
        inputs.push_back(context.reference.stub_objects.at(task.file));
      } else {
        inputs.push_back(context.reference.task_objects.at(owner + "/" + task.file));
      }
    }
    const fs::path dir = work.path() / ("variant-" + std::to_string(i));
    make_folder(dir);
    v.binary = dir / "driver";
    v.linked = link_program(context.tools, inputs, v.binary, box);
  });
  for (const variant& v : variants) {
    if (v.compiled && v.unlinkable.empty() && !v.linked.ok) {
      build_ok = false;
      result.build_log += "The driver does not link with " + join(v.files, ", ") + ":\n" + v.linked.log;
    }
  }
  result.build_ok = build_ok;
  const bool nothing_submitted = result.missing_files.size() == assignment.tasks.size();
  const std::vector<std::string> none;
  const double built_s = seconds_since(start);

  // Every test: a sandboxed run, then the trusted comparison. A variant's runs share sandboxes
  // (driver_batch.h): `jobs` batches of them per variant, run at once.
  make_folder(image_dir);
  result.tests.resize(context.tests.size());
  std::vector<std::vector<size_t>> runnable_of(variants.size());  // per variant: the tests to run
  for (size_t i = 0; i < context.tests.size(); ++i) {
    const prepared_test& t = context.tests[i];
    if (t.build) {
      const evaluation e = evaluate_build(t.spec, build_ok, result.build_log, nothing_submitted ? result.missing_files : none);
      result.tests[i] = scored_test(t.spec, e);
      continue;
    }
    const size_t which = variant_of.at(t.student_files);
    const variant& v = variants[which];
    if (!v.compiled) {
      std::string text;
      for (const std::string& f : v.files) {
        if (!compile_of.at(f)->ok)
          text += "Your " + f + " does not compile, so this test could not run:\n" + compile_of.at(f)->log;
      }
      if (text.empty() && in_kit) {
        text = "This test could not run: the kit links your own files for the tasks a test does not name (the "
               "grader links the reference's), and one of them does not compile.\n" + kit_link_failures;
      }
      result.tests[i] = failed_test(t.spec, text);
      continue;
    }
    if (!v.unlinkable.empty()) {
      result.tests[i] = failed_test(t.spec, v.unlinkable);
      continue;
    }
    if (!v.linked.ok) {
      result.tests[i] = failed_test(t.spec, "The test's driver could not be linked with your " + join(v.files, ", ") +
                                           ", so this test could not run:\n" + v.linked.log);
      continue;
    }
    runnable_of[which].push_back(i);
  }
  // A test's cost, for balancing: its expected outputs' size (the run writes as much, and the
  // comparison reads both), plus the cost of a run of its own.
  const auto cost_of = [&](size_t i) {
    double bytes = 1e5;
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(context.tests[i].expected, error)) bytes += double(entry.file_size(error));
    return bytes;
  };
  struct batch {
    size_t variant;
    std::vector<size_t> tests;
    double cost = 0;
  };
  std::vector<batch> batches;
  for (size_t which = 0; which < variants.size(); ++which) {
    std::vector<std::pair<double, size_t>> tests;
    for (size_t i : runnable_of[which]) tests.push_back({cost_of(i), i});
    std::stable_sort(tests.begin(), tests.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    const size_t first = batches.size();
    for (size_t b = 0; b < std::min(tests.size(), size_t(std::max(jobs, 1))); ++b) batches.push_back({which, {}});
    for (const auto& [cost, i] : tests) {  // each to the cheapest batch of its variant so far
      batch* cheapest = &batches[first];
      for (size_t b = first; b < batches.size(); ++b) cheapest = batches[b].cost < cheapest->cost ? &batches[b] : cheapest;
      cheapest->tests.push_back(i);
      cheapest->cost += cost;
    }
  }
  for (batch& b : batches) std::sort(b.tests.begin(), b.tests.end());
  // The longest batches first, so that the last one does not start late.
  std::stable_sort(batches.begin(), batches.end(), [](const batch& a, const batch& b) { return a.cost > b.cost; });
  std::vector<double> run_s(batches.size()), compare_s(batches.size());
  parallel_for(batches.size(), jobs, [&](size_t b) {
    const auto began = clock::now();
    const variant& v = variants[batches[b].variant];
    std::vector<batch_job> runs;
    for (size_t i : batches[b].tests) {
      const prepared_test& t = context.tests[i];
      runs.push_back({std::to_string(i), driver_input(t.spec.input, t.spec.id), {t.spec.time_limit_s, kit.sanitize}});
    }
    const fs::path root = work.path() / "runs" / std::to_string(b);
    const std::vector<driver_run> done = run_driver_batch(v.binary, root, runs, box);
    run_s[b] = seconds_since(began);
    for (size_t k = 0; k < runs.size(); ++k) {
      const size_t i = batches[b].tests[k];
      result.tests[i] = scored_run(context.tests[i], done[k], root / runs[k].name / "out", v.note, image_dir);
    }
    compare_s[b] = seconds_since(began) - run_s[b];
  });
  result.execution_time = seconds_since(start);
  if (std::getenv("GRADER_TIMING")) {
    double driver_s = 0, batches_s = 0, comparisons_s = 0;
    for (const test_result& t : result.tests) driver_s += t.wall_s;
    for (size_t b = 0; b < batches.size(); ++b) {
      batches_s += run_s[b];
      comparisons_s += compare_s[b];
    }
    for (size_t i = 0; i < files.size(); ++i)
      std::fprintf(stderr, "  compile %s %.2f s\n", files[i].c_str(), compiled[i].wall_s);
    for (const variant& v : variants)
      std::fprintf(stderr, "  link %s %.2f s\n", join(v.files, "+").c_str(), v.linked.wall_s);
    std::fprintf(stderr,
                 "grader timing: %s: intake %.2f s, compile %.2f s, link %.2f s, tests %.2f s (%zu sandboxes of "
                 "%.2f s in all, the driver runs in them %.2f s; comparisons %.2f s), total %.2f s\n",
                 label.c_str(), intake_s, compiled_s - intake_s, built_s - compiled_s, result.execution_time - built_s,
                 batches.size(), batches_s, driver_s, comparisons_s, result.execution_time);
    rusage self{}, children{};
    ::getrusage(RUSAGE_SELF, &self);
    ::getrusage(RUSAGE_CHILDREN, &children);
    const auto cpu = [](const rusage& u) {
      return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
    };
    std::fprintf(stderr, "grader timing: CPU of the grader so far %.2f s (%ld page faults), of its programs %.2f s\n",
                 cpu(self), self.ru_minflt, cpu(children));
  }
  return result;
}

}  // namespace grader
