// build/bin/grader: grades submissions of the kit's assignments (docs/instructors/grader.md).
//   grader grade <assignment> <submission> [--out DIR] [--tests DIR]... [--jobs N] [--format F] [--layout L]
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
#include <iostream>

#include "commands/batch.h"
#include "commands/bench.h"
#include "commands/commands.h"
#include "commands/selftest.h"
#include "common/manifest.h"

namespace fs = std::filesystem;
using namespace grader;

namespace {

// What the command line says: the option values, shared by the subcommands that take them, and
// which subcommand was given.
struct command_line {
  std::string manifest_path;
  std::string assignment, submission, out_dir = "grader-results", folder;
  std::vector<std::string> test_dirs;
  int jobs = 1, count = 20;
  bool force = false;
  std::string format = "gradescope";
  std::string layout = "auto";
  test_selection graded;
  std::string handout;
  bool check = false;
  selftest_options self;
  std::string kit_dir;
  std::string zip_path = "autograder.zip";
  CLI::App *grade = nullptr, *batch = nullptr, *reference = nullptr, *list = nullptr, *bench = nullptr,
           *rubric = nullptr, *selftest = nullptr, *export_kit = nullptr, *gradescope = nullptr;
};

void add_selection(CLI::App* command, test_selection& selection) {
  command->add_option("--task", selection.tasks, "Only the tests of this task id, e.g. A2T1 (repeatable)");
  command->add_option("--test", selection.test_ids, "Only this test id (repeatable; grader list shows them)");
}

void add_grading_commands(CLI::App& app, command_line& c) {
  c.grade = app.add_subcommand("grade", "Grade one submission: a folder, a .zip or a single task file");
  c.grade->add_option("assignment", c.assignment, "a0, a1, a2, ...")->required();
  c.grade->add_option("submission", c.submission, "The submission")->required();
  c.grade->add_option("--out", c.out_dir, "Where results.json, report.html and images/ go")->capture_default_str();
  c.grade->add_option("--tests", c.test_dirs, "A further folder of test files (repeatable)");
  c.grade->add_option("--jobs", c.jobs, "Parallel compiles and runs")->check(CLI::Range(1, 64));
  add_selection(c.grade, c.graded);
  c.grade->add_option("--format", c.format, "results.json for gradescope or prairielearn")
      ->check(CLI::IsMember({"gradescope", "prairielearn"}))
      ->capture_default_str();
  c.grade->add_option("--layout", c.layout,
                      "Read the submission as the kit's task files (kit) or the GAMES101 skeleton's own files "
                      "(course: main.cpp, rasterizer.cpp/.hpp, Triangle.cpp/.hpp); auto recognises them")
      ->check(CLI::IsMember({"auto", "course", "kit"}))
      ->capture_default_str();

  c.batch = app.add_subcommand("batch", "Grade every submission in a folder, resumably");
  c.batch->add_option("assignment", c.assignment)->required();
  c.batch->add_option("folder", c.folder, "One sub-folder, .zip or .cpp per submission")->required();
  c.batch->add_option("--out", c.out_dir, "Results: <out>/<submission>/, <out>/gradebook.csv")->required();
  c.batch->add_option("--jobs", c.jobs, "Submissions graded at once")->check(CLI::Range(1, 64));
  c.batch->add_flag("--force", c.force, "Grade again the submissions that already have results");
  c.batch->add_option("--tests", c.test_dirs, "A further folder of test files (repeatable)");
  add_selection(c.batch, c.graded);

  c.reference = app.add_subcommand("reference", "Build and cache the reference's expected outputs");
  c.reference->add_option("assignment", c.assignment)->required();
  c.reference->add_option("--tests", c.test_dirs, "A further folder of test files (repeatable)");
  c.reference->add_option("--jobs", c.jobs, "Parallel compiles and runs")->check(CLI::Range(1, 64));
}

void add_listing_commands(CLI::App& app, command_line& c) {
  c.list = app.add_subcommand("list", "The assignments, their tasks, tests and points");
  c.list->add_option("assignment", c.assignment, "Only this one");
  c.list->add_option("--tests", c.test_dirs, "A further folder of test files (needs the assignment)");

  c.bench = app.add_subcommand("bench", "Time one submission and a batch with --jobs 1 and 2");
  c.bench->add_option("assignment", c.assignment)->required();
  c.bench->add_option("--submission", c.submission, "Default: the reference's task files");
  c.bench->add_option("--count", c.count, "Submissions in the batch")->check(CLI::Range(1, 500))->capture_default_str();

  c.rubric = app.add_subcommand(
      "rubric", "The handout's rubric and public-test tables, from grader/rubrics/<a>.json and the test files");
  c.rubric->add_option("assignment", c.assignment)->required();
  c.rubric->add_option("--handout", c.handout, "Write them into this handout, between its rubric markers");
  c.rubric->add_flag("--check", c.check, "With --handout: change nothing, exit 1 when the handout is stale");
  c.rubric->add_option("--tests", c.test_dirs, "A further folder of test files (repeatable)");
}

void add_kit_commands(CLI::App& app, command_line& c) {
  c.selftest = app.add_subcommand(
      "selftest", "Run the public tests on your own task files, as the grader runs them; exit 1 if one fails");
  c.selftest->add_option("assignment", c.self.assignment, "a0, a1, a2, ...")->required();
  c.selftest->add_option("submission", c.self.submission, "Default: the kit's assignments/<assignment>/ (your files)");
  add_selection(c.selftest, c.self.selection);
  c.selftest->add_option("--out", c.self.out, "Where results.json and report.html go (default: <build>/selftest/<a>)");
  c.selftest->add_option("--tests", c.test_dirs, "A further folder of test files (repeatable)");
  c.selftest->add_option("--jobs", c.self.jobs, "Parallel compiles and runs")->check(CLI::Range(1, 64))->capture_default_str();

  c.export_kit = app.add_subcommand(
      "export-kit", "Write the student kit: everything but reference/, the hidden tests and their outputs");
  c.export_kit->add_option("dir", c.kit_dir, "An absent or empty folder")->required();
  c.export_kit->add_option("--jobs", c.jobs, "Parallel compiles and runs")->check(CLI::Range(1, 64));

  CLI::App* package = app.add_subcommand("package", "Package an assignment's autograder for a grading service");
  package->require_subcommand(1);
  c.gradescope = package->add_subcommand(
      "gradescope", "Gradescope's autograder zip: setup.sh, run_autograder, the sources, reference and tests");
  c.gradescope->add_option("assignment", c.assignment)->required();
  c.gradescope->add_option("-o,--output", c.zip_path, "The zip to write (replaced)")->capture_default_str();
}

std::vector<fs::path> checked_test_dirs(const std::vector<std::string>& test_dirs) {
  std::vector<fs::path> dirs(test_dirs.begin(), test_dirs.end());
  for (const fs::path& dir : dirs) {
    if (!fs::is_directory(dir)) throw std::invalid_argument("--tests: no such folder: " + dir.string());
  }
  return dirs;
}

// The commands that run student code (or, for export-kit, the reference), in a checked sandbox.
int dispatch_sandboxed(const manifest& kit, command_line& c, const std::vector<fs::path>& extra) {
  const std::string assignment = *c.selftest ? c.self.assignment : c.assignment;
  if (!*c.export_kit) kit.assignment(assignment);  // a usage error when unknown
  const sandbox& box = checked_sandbox(kit, std::cerr);
  if (*c.grade) {
    const results_format format = c.format == "prairielearn" ? results_format::prairielearn : results_format::gradescope;
    return run_grade(kit, {assignment, c.submission, c.out_dir, extra, c.graded, c.jobs, format,
                           parse_layout_choice(c.layout)},
                     box, std::cout, std::cerr);
  }
  if (*c.batch) return run_batch(kit, {assignment, c.folder, c.out_dir, c.jobs, c.force, extra, c.graded}, box, std::cout, std::cerr);
  if (*c.reference) return run_reference(kit, assignment, extra, c.jobs, box, std::cout, std::cerr);
  if (*c.selftest) {
    c.self.extra_test_dirs = extra;
    return run_selftest(kit, c.self, box, std::cout, std::cerr);
  }
  if (*c.export_kit) return run_export_kit(kit, c.kit_dir, c.jobs, box, std::cout, std::cerr);
  if (*c.bench) return run_bench(kit, assignment, c.submission, c.count, std::cout);
  return 0;
}

int dispatch(command_line& c) {
  const manifest kit = load_manifest(c.manifest_path.empty() ? default_manifest_path() : fs::path(c.manifest_path));
  const std::vector<fs::path> extra = checked_test_dirs(c.test_dirs);
  if (*c.list) return run_list(kit, c.assignment, extra, std::cout);
  if (*c.rubric) return run_rubric(kit, {c.assignment, c.handout, c.check, extra}, std::cout);
  if (!kit.has_reference && !*c.selftest) {
    throw std::invalid_argument(
        "this is the student kit: it has no reference solutions and no hidden tests, so only selftest, list and "
        "rubric run here (grader selftest <assignment>)");
  }
  if (*c.gradescope) return run_package_gradescope(kit, c.assignment, c.zip_path, std::cout);
  return dispatch_sandboxed(kit, c, extra);
}

}  // namespace

int main(int argc, char** argv) {
  // Freed memory is kept for the next test's outputs, not given back and faulted in again: page
  // faults cost the grader more than its own work on the course's (virtual) machine.
  ::mallopt(M_MMAP_THRESHOLD, 32 << 20);
  ::mallopt(M_TRIM_THRESHOLD, 1 << 30);
  CLI::App app{"Grades submissions of the course kit's assignments (docs/instructors/grader.md)."};
  app.require_subcommand(1);
  command_line c;
  app.add_option("--manifest", c.manifest_path, "The build's manifest (default: <build>/grader/manifest.json)");
  add_grading_commands(app, c);
  add_listing_commands(app, c);
  add_kit_commands(app, c);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  }
  try {
    return dispatch(c);
  } catch (const std::invalid_argument& e) {
    std::cerr << "grader: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "grader: " << e.what() << "\n";
    return 3;
  }
}
