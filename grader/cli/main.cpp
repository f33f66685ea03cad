// build/bin/grader: grades submissions of the kit's assignments (docs/grader.md).
//   grader grade <assignment> <submission> [--out DIR] [--tests DIR]... [--jobs N]
//   grader batch <assignment> <folder> --out DIR [--jobs N] [--force] [--tests DIR]...
//   grader reference <assignment> [--tests DIR]...
//   grader list [<assignment> [--tests DIR]...]
//   grader bench <assignment> [--submission PATH] [--count N]
// Exit status: 0 when grading completed (whatever the score), 2 for a usage error, 3 when the
// grader itself failed (its reference side, a test file, the sandbox).

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iomanip>
#include <iostream>

#include "batch.h"
#include "bench.h"
#include "evaluation.h"
#include "grade.h"
#include "manifest.h"
#include "reference_cache.h"
#include "results.h"
#include "sandbox.h"
#include "submission_output.h"
#include "temp_dir.h"
#include "test_spec.h"

namespace fs = std::filesystem;
using namespace grader;

namespace {

std::string points(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

void check_test_dirs(const std::vector<fs::path>& dirs) {
  for (const fs::path& dir : dirs) {
    if (!fs::is_directory(dir)) throw std::invalid_argument("--tests: no such folder: " + dir.string());
  }
}

void print_result(const grading_result& r, const assignment_info& a, const fs::path& out) {
  const std::vector<std::string> numbers = test_numbers(r, a);
  const double score = total_score(r), max = max_points(r);
  for (size_t i = 0; i < r.tests.size(); ++i) {
    const test_result& t = r.tests[i];
    std::cout << std::left << std::setw(6) << numbers[i] << std::right << std::setw(6) << points(t.score) << " / "
              << std::left << std::setw(5) << points(t.spec.points) << std::setw(7) << t.status << t.spec.name;
    if (t.mistake) std::cout << "  [" << *t.mistake << "]";
    std::cout << "\n";
  }
  std::cout << "total " << points(std::round(score * 100) / 100) << " / " << points(max) << " (" << r.sandbox
            << " sandbox, " << std::fixed << std::setprecision(1) << r.execution_time << " s)\n"
            << std::defaultfloat;
  if (!r.missing_files.empty()) {
    std::cout << "missing (stub graded):";
    for (const std::string& f : r.missing_files) std::cout << " " << f;
    std::cout << "\n";
  }
  if (!r.unknown_files.empty()) {
    std::cout << "ignored:";
    for (const std::string& f : r.unknown_files) std::cout << " " << f;
    std::cout << "\n";
  }
  std::cout << "results: " << (out / "results.json").string() << "\nreport:  " << (out / "report.html").string()
            << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Grades submissions of the course kit's assignments (docs/grader.md)."};
  app.require_subcommand(1);
  std::string manifest_path;
  app.add_option("--manifest", manifest_path, "The build's manifest (default: <build>/grader/manifest.json)");

  std::string assignment, submission, out_dir = "grader-results", folder;
  std::vector<std::string> test_dirs;
  int jobs = 1, count = 20;
  bool force = false;

  CLI::App* grade = app.add_subcommand("grade", "Grade one submission: a folder, a .zip or a single task file");
  grade->add_option("assignment", assignment, "a0, a1, a2, ...")->required();
  grade->add_option("submission", submission, "The submission")->required();
  grade->add_option("--out", out_dir, "Where results.json, report.html and images/ go")->capture_default_str();
  grade->add_option("--tests", test_dirs, "A further folder of test files (repeatable)");
  grade->add_option("--jobs", jobs, "Parallel compiles and runs")->check(CLI::Range(1, 64));

  CLI::App* batch = app.add_subcommand("batch", "Grade every submission in a folder, resumably");
  batch->add_option("assignment", assignment)->required();
  batch->add_option("folder", folder, "One sub-folder, .zip or .cpp per submission")->required();
  batch->add_option("--out", out_dir, "Results: <out>/<submission>/, <out>/gradebook.csv")->required();
  batch->add_option("--jobs", jobs, "Submissions graded at once")->check(CLI::Range(1, 64));
  batch->add_flag("--force", force, "Grade again the submissions that already have results");
  batch->add_option("--tests", test_dirs, "A further folder of test files (repeatable)");

  CLI::App* reference = app.add_subcommand("reference", "Build and cache the reference's expected outputs");
  reference->add_option("assignment", assignment)->required();
  reference->add_option("--tests", test_dirs, "A further folder of test files (repeatable)");
  reference->add_option("--jobs", jobs, "Parallel compiles and runs")->check(CLI::Range(1, 64));

  CLI::App* list = app.add_subcommand("list", "The assignments, their tasks, tests and points");
  list->add_option("assignment", assignment, "Only this one");
  list->add_option("--tests", test_dirs, "A further folder of test files (needs the assignment)");

  CLI::App* bench = app.add_subcommand("bench", "Time one submission and a batch with --jobs 1 and 2");
  bench->add_option("assignment", assignment)->required();
  bench->add_option("--submission", submission, "Default: the reference's task files");
  bench->add_option("--count", count, "Submissions in the batch")->check(CLI::Range(1, 500))->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  }

  try {
    const manifest kit = load_manifest(manifest_path.empty() ? default_manifest_path() : fs::path(manifest_path));
    std::vector<fs::path> extra(test_dirs.begin(), test_dirs.end());
    check_test_dirs(extra);
    if (*list) {
      if (!extra.empty() && assignment.empty()) throw std::invalid_argument("list --tests: name the assignment");
      if (!assignment.empty()) kit.assignment(assignment);
      for (const auto& [name, a] : kit.assignments) {
        if (!assignment.empty() && name != assignment) continue;
        std::vector<fs::path> dirs;
        if (fs::is_directory(kit.tests_dir(name))) dirs.push_back(kit.tests_dir(name));
        dirs.insert(dirs.end(), extra.begin(), extra.end());
        const std::vector<test_spec> tests = load_tests(dirs, name);
        double bonus = 0;
        for (const test_spec& t : tests) bonus += t.bonus ? t.points : 0;
        std::cout << name << ": " << tests.size() << " tests, " << points(max_points(tests)) << " points";
        if (bonus > 0) std::cout << " + " << points(bonus) << " bonus";
        if (!a.upstream.empty()) {
          std::cout << " (builds on";
          for (const std::string& up : a.upstream) std::cout << " " << up;
          std::cout << ")";
        }
        std::cout << "\n";
        for (const task_file& task : a.tasks) {
          double task_points = 0;
          int task_tests = 0;
          for (const test_spec& t : tests) {
            if (!is_build_test(t) && std::find(t.tasks.begin(), t.tasks.end(), task.id) != t.tasks.end()) {
              task_points += t.points;
              ++task_tests;
            }
          }
          std::cout << "  " << task.id << "  " << std::left << std::setw(28) << task.file << std::right << std::setw(3)
                    << task_tests << " tests " << std::setw(5) << points(task_points) << " points  " << task.title
                    << "\n";
        }
        for (const test_spec& t : tests) {
          std::cout << "    " << std::left << std::setw(36) << t.id << std::right << std::setw(5) << points(t.points)
                    << "  " << std::left << std::setw(15) << to_string(t.visibility) << t.name << "\n";
        }
      }
      return 0;
    }
    kit.assignment(assignment);  // a usage error when unknown
    const sandbox& box = sandbox::instance();
    if (box.mode() == sandbox_mode::rlimits) {
      std::cerr << "grader: sandbox in " << box.mode_name() << " mode: " << sandbox::fallback_reason() << ". "
                << (box.landlock() ? "Landlock limits what student code can reach; the resource limits hold."
                                   : "Student code runs with resource limits and a private temporary folder, but "
                                     "can read what the grader's user can (no Landlock on this kernel).")
                << "\n";
    }
    if (*grade) {
      if (!fs::exists(submission)) throw std::invalid_argument("no such submission: " + submission);
      const grading_context context = prepare_grading(kit, assignment, extra, jobs, box, &std::cerr);
      const fs::path out = out_dir;
      const std::unique_ptr<temp_dir> work = make_work_dir();
      const grading_result r = grade_into(context, submission, submission, out, work->path(), jobs);
      print_result(r, *context.assignment, out);
      return 0;
    }
    if (*batch) {
      batch_options options{assignment, folder, out_dir, jobs, force, extra};
      return run_batch(kit, options, box, std::cout, std::cerr);
    }
    if (*reference) {
      const grading_context context = prepare_grading(kit, assignment, extra, jobs, box, &std::cerr);
      size_t models = 0;
      for (const prepared_test& t : context.tests) models += t.mistakes.size();
      std::cout << assignment << ": reference outputs of " << context.tests.size() << " tests and " << models
                << " mistake models are in " << context.reference.dir.string() << "\n";
      return 0;
    }
    if (*bench) {
      return run_bench(kit, assignment, submission, count, std::cout);
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << "grader: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "grader: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
