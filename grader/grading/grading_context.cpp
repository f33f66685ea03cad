#include "grading_context.h"

#include <algorithm>

#include "common/job_pool.h"
#include "evaluation/data/rubric_file.h"
#include "sandbox/driver_run.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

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

// The tests to grade: those loaded that `selected` accepts (all when it is empty).
std::vector<test_spec> selected_tests(const manifest& kit, const std::string& assignment,
                                      const std::vector<fs::path>& extra_test_dirs, const test_filter& selected) {
  std::vector<test_spec> specs = load_assignment_tests(kit, assignment, extra_test_dirs);
  if (specs.empty())
    throw spec_error("no tests for " + assignment + " (looked in " + kit.tests_dir(assignment).string() + ")");
  if (selected) {
    specs.erase(std::remove_if(specs.begin(), specs.end(), [&](const test_spec& t) { return !selected(t); }), specs.end());
    if (specs.empty()) throw spec_error("no test of " + assignment + " is selected");
  }
  return specs;
}

prepared_test prepare_test(const test_spec& spec, const manifest& kit, const assignment_info& assignment) {
  prepared_test t;
  t.spec = spec;
  t.build = is_build_test(spec);
  t.student_files = student_files_of(spec, kit, assignment);
  if (!t.build) t.mistakes = mistakes_for(spec);
  t.mistake_outs.resize(t.mistakes.size());
  return t;
}

// One run of the reference driver: a test's own input, or one of its mistake models'.
struct reference_input {
  size_t test;
  int mistake;  // -1: the test's own input
};

// One run per test input and per mistake model with an input.
std::vector<reference_input> reference_inputs(const std::vector<prepared_test>& tests) {
  std::vector<reference_input> runs;
  for (size_t i = 0; i < tests.size(); ++i) {
    if (tests[i].build) continue;
    runs.push_back({i, -1});
    for (size_t m = 0; m < tests[i].mistakes.size(); ++m) {
      if (!tests[i].mistakes[m].input.is_null()) runs.push_back({i, int(m)});
    }
  }
  return runs;
}

// The reference's outputs for every run, in `jobs` batches: the k-th run in batch k % jobs.
std::vector<reference_run> run_reference(const grading_context& context, const std::vector<reference_input>& runs,
                                         int jobs) {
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
    const std::vector<reference_run> done = reference_outputs(context.reference, inputs, limits, *context.box);
    for (size_t k = b, j = 0; k < runs.size(); k += batches, ++j) results[k] = done[j];
  });
  return results;
}

// Each test's expected outputs and its mistake models' outputs; a model whose run failed is left
// out (said in `log`), a test whose own run failed is the grader's fault.
void keep_reference_outputs(std::vector<prepared_test>& tests, const std::vector<reference_input>& runs,
                            const std::vector<reference_run>& results, std::ostream* log) {
  std::vector<std::vector<bool>> keep(tests.size());
  for (size_t i = 0; i < tests.size(); ++i) keep[i].assign(tests[i].mistakes.size(), true);
  for (size_t k = 0; k < runs.size(); ++k) {
    prepared_test& t = tests[runs[k].test];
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
  for (size_t i = 0; i < tests.size(); ++i) {
    prepared_test& t = tests[i];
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
}

}  // namespace

std::vector<test_spec> load_assignment_tests(const manifest& kit, const std::string& assignment,
                                             const std::vector<fs::path>& extra_test_dirs) {
  std::vector<fs::path> dirs;
  if (fs::is_directory(kit.tests_dir(assignment))) dirs.push_back(kit.tests_dir(assignment));
  dirs.insert(dirs.end(), extra_test_dirs.begin(), extra_test_dirs.end());
  std::vector<test_spec> tests = load_tests(dirs, assignment);
  const fs::path rubric_file = kit.root / "grader" / "rubrics" / (assignment + ".json");
  if (fs::exists(rubric_file)) weigh_conventions(tests, load_rubric(rubric_file));
  return tests;
}

grading_context prepare_grading(const manifest& kit, const std::string& assignment,
                                const std::vector<fs::path>& extra_test_dirs, int jobs, const sandbox& box,
                                std::ostream* log, const test_filter& selected) {
  grading_context context;
  context.kit = &kit;
  context.assignment = &kit.assignment(assignment);
  context.box = &box;
  context.tools = make_toolchain(kit);
  const std::vector<test_spec> specs = selected_tests(kit, assignment, extra_test_dirs, selected);
  context.reference = prepare_reference(kit, context.tools, assignment, jobs, box, log);
  for (const test_spec& spec : specs) context.tests.push_back(prepare_test(spec, kit, *context.assignment));
  const std::vector<reference_input> runs = reference_inputs(context.tests);
  const std::vector<reference_run> results = run_reference(context, runs, jobs);
  keep_reference_outputs(context.tests, runs, results, log);
  return context;
}

}  // namespace grader
