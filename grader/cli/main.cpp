// build/bin/grader: grades submissions of the kit's assignments (docs/grader.md).
//   grader grade <assignment> <submission> [--out DIR] [--tests DIR]... [--jobs N] [--format F]
//   grader batch <assignment> <folder> --out DIR [--jobs N] [--force] [--tests DIR]...
//   grader reference <assignment> [--tests DIR]...
//   grader list [<assignment> [--tests DIR]...]
//   grader bench <assignment> [--submission PATH] [--count N]
//   grader rubric <assignment> [--handout FILE [--check]]
//   grader selftest <assignment> [<submission>] [--task ID]... [--test ID]... [--out DIR]
//   grader export-kit <dir> [--jobs N]
//   grader package gradescope <assignment> [-o autograder.zip]
// Exit status: 0 when grading completed (whatever the score), 2 for a usage error, 3 when the
// grader itself failed (its reference side, a test file, the sandbox, or a bare rlimits sandbox
// not allowed by GRADER_ALLOW_UNSAFE_SANDBOX=1). selftest alone answers 1
// when a public test failed. In the student kit (no reference/) only list, rubric and selftest run.

#include <malloc.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>

#include "common/atomic_file.h"
#include "commands/batch.h"
#include "commands/bench.h"
#include "evaluation/evaluation.h"
#include "kit/export_kit.h"
#include "grading/grade.h"
#include "kit/gradescope_package.h"
#include "common/manifest.h"
#include "grading/reference_cache.h"
#include "common/points_text.h"
#include "results/result_table.h"
#include "results/scoring.h"
#include "kit/rubric.h"
#include "sandbox/landlock.h"
#include "sandbox/sandbox.h"
#include "commands/selftest.h"
#include "grading/submission_output.h"
#include "common/temp_dir.h"
#include "evaluation/test_spec.h"

namespace fs = std::filesystem;
using namespace grader;

namespace {

void check_test_dirs(const std::vector<fs::path>& dirs) {
  for (const fs::path& dir : dirs) {
    if (!fs::is_directory(dir)) throw std::invalid_argument("--tests: no such folder: " + dir.string());
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Freed memory is kept for the next test's outputs, not given back and faulted in again: page
  // faults cost the grader more than its own work on the course's (virtual) machine.
  ::mallopt(M_MMAP_THRESHOLD, 32 << 20);
  ::mallopt(M_TRIM_THRESHOLD, 1 << 30);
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
  std::string format = "gradescope";
  test_selection graded;
  const auto add_selection = [](CLI::App* command, test_selection& selection) {
    command->add_option("--task", selection.tasks, "Only the tests of this task id, e.g. A2T1 (repeatable)");
    command->add_option("--test", selection.test_ids, "Only this test id (repeatable; grader list shows them)");
  };
  add_selection(grade, graded);
  grade->add_option("--format", format, "results.json for gradescope or prairielearn")
      ->check(CLI::IsMember({"gradescope", "prairielearn"}))
      ->capture_default_str();

  CLI::App* batch = app.add_subcommand("batch", "Grade every submission in a folder, resumably");
  batch->add_option("assignment", assignment)->required();
  batch->add_option("folder", folder, "One sub-folder, .zip or .cpp per submission")->required();
  batch->add_option("--out", out_dir, "Results: <out>/<submission>/, <out>/gradebook.csv")->required();
  batch->add_option("--jobs", jobs, "Submissions graded at once")->check(CLI::Range(1, 64));
  batch->add_flag("--force", force, "Grade again the submissions that already have results");
  batch->add_option("--tests", test_dirs, "A further folder of test files (repeatable)");
  add_selection(batch, graded);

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

  std::string handout;
  bool check = false;
  CLI::App* rubric_cmd = app.add_subcommand(
      "rubric", "The handout's rubric and public-test tables, from grader/rubrics/<a>.json and the test files");
  rubric_cmd->add_option("assignment", assignment)->required();
  rubric_cmd->add_option("--handout", handout, "Write them into this handout, between its rubric markers");
  rubric_cmd->add_flag("--check", check, "With --handout: change nothing, exit 1 when the handout is stale");
  rubric_cmd->add_option("--tests", test_dirs, "A further folder of test files (repeatable)");

  selftest_options self;
  CLI::App* selftest = app.add_subcommand(
      "selftest", "Run the public tests on your own task files, as the grader runs them; exit 1 if one fails");
  selftest->add_option("assignment", self.assignment, "a0, a1, a2, ...")->required();
  selftest->add_option("submission", self.submission, "Default: the kit's assignments/<assignment>/ (your files)");
  add_selection(selftest, self.selection);
  selftest->add_option("--out", self.out, "Where results.json and report.html go (default: <build>/selftest/<a>)");
  selftest->add_option("--tests", test_dirs, "A further folder of test files (repeatable)");
  selftest->add_option("--jobs", self.jobs, "Parallel compiles and runs")->check(CLI::Range(1, 64))->capture_default_str();

  std::string kit_dir;
  CLI::App* export_cmd = app.add_subcommand(
      "export-kit", "Write the student kit: everything but reference/, the hidden tests and their outputs");
  export_cmd->add_option("dir", kit_dir, "An absent or empty folder")->required();
  export_cmd->add_option("--jobs", jobs, "Parallel compiles and runs")->check(CLI::Range(1, 64));

  std::string zip_path = "autograder.zip";
  CLI::App* package = app.add_subcommand("package", "Package an assignment's autograder for a grading service");
  package->require_subcommand(1);
  CLI::App* gradescope = package->add_subcommand(
      "gradescope", "Gradescope's autograder zip: setup.sh, run_autograder, the sources, reference and tests");
  gradescope->add_option("assignment", assignment)->required();
  gradescope->add_option("-o,--output", zip_path, "The zip to write (replaced)")->capture_default_str();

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
        const std::vector<test_spec> tests = load_assignment_tests(kit, name, extra);
        double bonus = 0;
        for (const test_spec& t : tests) bonus += t.bonus ? t.points : 0;
        std::cout << name << ": " << tests.size() << " tests, " << points_text(max_points(tests)) << " points";
        if (bonus > 0) std::cout << " + " << points_text(bonus) << " bonus";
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
                    << task_tests << " tests " << std::setw(5) << points_text(task_points) << " points  " << task.title
                    << "\n";
        }
        for (const test_spec& t : tests) {
          std::cout << "    " << std::left << std::setw(36) << t.id << std::right << std::setw(5) << points_text(t.points)
                    << "  " << std::left << std::setw(15) << to_string(t.visibility) << t.name << "\n";
        }
      }
      return 0;
    }
    if (*rubric_cmd) {
      kit.assignment(assignment);
      const rubric r = load_rubric(kit.root / "grader" / "rubrics" / (assignment + ".json"));
      const std::string section =
          rubric_begin_marker(assignment) + "\n\n" + rubric_markdown(r, load_assignment_tests(kit, assignment, extra), assignment) + "\n";
      if (check && handout.empty()) throw std::invalid_argument("rubric --check needs --handout FILE");
      if (handout.empty()) {
        std::cout << section;
        return 0;
      }
      const std::string old_text = read_file(handout);
      const std::string new_text = handout_with_rubric(old_text, section, handout);
      if (new_text == old_text) {
        std::cout << handout << ": the rubric is up to date\n";
        return 0;
      }
      if (check) {
        std::cout << handout << ": the rubric is stale; run: build/bin/grader rubric " << assignment << " --handout "
                  << handout << "\n";
        return 1;
      }
      write_file_atomic(handout, new_text);
      std::cout << handout << ": rubric updated\n";
      return 0;
    }
    if (!kit.has_reference && !*selftest) {
      throw std::invalid_argument(
          "this is the student kit: it has no reference solutions and no hidden tests, so only selftest, list and "
          "rubric run here (grader selftest <assignment>)");
    }
    if (*gradescope) {
      const gradescope_package p = package_gradescope(kit, assignment, zip_path);
      std::cout << "Gradescope autograder for " << assignment << ": " << p.zip.string() << ", " << p.files
                << " files, " << std::fixed << std::setprecision(2) << double(p.zip_bytes) / (1 << 20)
                << " MiB (docs/instructors.md, \"Gradescope\")\n";
      return 0;
    }
    if (*selftest) assignment = self.assignment;
    if (!*export_cmd) kit.assignment(assignment);  // a usage error when unknown
    const sandbox& box = sandbox::instance();
    // Bare rlimits hides no file from student code: only when asked for by name (the student
    // kit, with nothing hidden, needs no asking).
    const char* allow_unsafe = std::getenv("GRADER_ALLOW_UNSAFE_SANDBOX");
    if (box.mode() == sandbox_mode::rlimits && !box.landlock() && kit.has_reference &&
        !(allow_unsafe && std::string(allow_unsafe) == "1")) {
      throw std::runtime_error(
          "refusing to run student code in the bare rlimits sandbox (" + sandbox::fallback_reason() +
          (landlock_ruleset::abi() > 0 ? "" : "; and this kernel has no Landlock") +
          "): it hides no file, so a submission could read the reference, the hidden tests, the cached expected "
          "outputs and other submissions (docs/instructors.md, \"What a submission can reach\"). Install bubblewrap "
          "(Debian package bubblewrap) where user namespaces work, or use a kernel with Landlock; to grade anyway, "
          "unsafely, set GRADER_ALLOW_UNSAFE_SANDBOX=1");
    }
    if (box.mode() == sandbox_mode::rlimits) {
      std::cerr << "grader: sandbox in " << box.mode_name() << " mode: " << sandbox::fallback_reason() << ". "
                << (box.landlock() ? "Landlock limits what student code can reach; the resource limits hold."
                                   : "Student code runs with resource limits and a private temporary folder, but "
                                     "can read what the grader's user can (no Landlock on this kernel).")
                << "\n";
    }
    if (*grade) {
      if (!fs::exists(submission)) throw std::invalid_argument("no such submission: " + submission);
      const grading_context context =
          prepare_grading(kit, assignment, extra, jobs, box, &std::cerr, selection_filter(graded, kit, assignment, extra));
      const fs::path out = out_dir;
      const std::unique_ptr<temp_dir> work = make_work_dir();
      const grading_result r = grade_into(context, submission, submission, out, work->path(), jobs,
                                          format == "prairielearn" ? results_format::prairielearn : results_format::gradescope);
      print_result_table(std::cout, r, *context.assignment, out);
      return 0;
    }
    if (*batch) {
      batch_options options{assignment, folder, out_dir, jobs, force, extra, graded};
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
    if (*selftest) {
      self.extra_test_dirs = extra;
      return run_selftest(kit, self, box, std::cout, std::cerr);
    }
    if (*export_cmd) {
      const kit_export e = export_kit(kit, kit_dir, jobs, box, &std::cerr);
      std::cout << "student kit: " << e.dir.string() << ", " << e.files << " files, " << std::fixed
                << std::setprecision(1) << double(e.bytes) / (1 << 20) << " MiB; public tests:";
      for (const auto& [name, n] : e.public_tests) std::cout << " " << name << " " << n;
      std::cout << "\n";
      if (e.leaks.empty()) {
        std::cout << "scanned: no reference function body (" << e.secrets.bodies.size() << "), hidden test id ("
                  << e.secrets.hidden_ids.size() << "), hidden test file or hidden expected output is in it\n";
        return 0;
      }
      for (const kit_leak& leak : e.leaks) std::cerr << "LEAK " << leak.file.string() << ": " << leak.what << "\n";
      std::cerr << "grader: the kit in " << e.dir.string() << " holds what students must not see (above); do not "
                << "hand it out\n";
      return 3;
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
