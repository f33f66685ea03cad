#include "grade.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>

#include "common/atomic_file.h"
#include "common/temp_dir.h"
#include "course_build.h"
#include "course_layout.h"
#include "intake.h"
#include "link_plan.h"
#include "results/likeliest_mistake.h"
#include "results/scoring.h"
#include "student_build.h"
#include "test_runs.h"
#include "zip_archive.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

using clock = std::chrono::steady_clock;

double seconds_since(clock::time_point start) { return std::chrono::duration<double>(clock::now() - start).count(); }

// When each stage ended, in seconds since the grading began (GRADER_TIMING=1 prints them).
struct stage_times {
  double intake = 0, compiled = 0, built = 0;
};

grading_result empty_result(const grading_context& context, const std::string& label) {
  grading_result result;
  result.assignment = context.assignment->name;
  result.submission = label;
  result.sandbox = context.box->mode_name();
  result.sandbox_limits = sandbox::limits_name();
  return result;
}

// The submission staged into <work>/src; nothing when it could not be read, and then every test
// has failed, saying why.
std::optional<staged_submission> take_in(const grading_context& context, const fs::path& submission,
                                         const fs::path& work, grading_result& result) {
  const fs::path staging = work / "src";
  const fs::path scratch = work / "scratch";
  make_folder(staging);
  make_folder(scratch);
  staged_submission staged;
  try {
    const submission_files opened = open_submission(submission, *context.kit, *context.assignment, scratch, *context.box);
    const course_recognition course = recognise_course_layout(opened, *context.assignment);
    if (read_as_course(context.layout, course, *context.kit, *context.assignment)) {
      staged = stage_course_files(opened, course, *context.assignment, staging);
    } else {
      staged = stage_task_files(opened, *context.kit, *context.assignment, staging);
    }
  } catch (const submission_error& e) {
    result.unreadable = e.what();
    result.build_log = "The submission could not be read: " + result.unreadable;
    for (const prepared_test& t : context.tests) result.tests.push_back(failed_test(t.spec, result.build_log));
    return std::nullopt;
  }
  result.unknown_files = staged.unknown_files;
  result.missing_files = staged.missing_files;
  result.layout_line = staged.layout_line;
  if (!staged.layout_line.empty()) result.build_log += staged.layout_line + "\n";
  for (const std::string& note : staged.notes) result.build_log += "Submission: " + note + "\n";
  return staged;
}

// Task id -> file, for the task files of the submission that are the untouched stub: missing (the
// stub was staged in their place) or the same text as the stub.
std::map<std::string, std::string> stub_files(const grading_context& context, const fs::path& staged) {
  std::map<std::string, std::string> stubs;
  for (const task_file& task : context.assignment->tasks) {
    const fs::path mine = staged / task.file, stub = context.kit->stub(context.assignment->name, task.file);
    std::error_code ec;
    if (!fs::exists(mine, ec) || (fs::exists(stub, ec) && read_file(mine) == read_file(stub))) stubs[task.id] = task.file;
  }
  return stubs;
}

// Scores the tests that run no driver: the build tests, and those whose variant could not be
// built. Returns, per variant, the tests left to run.
std::vector<std::vector<size_t>> score_tests_without_runs(const grading_context& context, const link_plan& plan,
                                                          const student_build& build, grading_result& result) {
  const bool in_kit = !context.kit->has_reference;
  const bool nothing_submitted = result.missing_files.size() == context.assignment->tasks.size();
  const std::vector<std::string> none;
  result.tests.resize(context.tests.size());
  std::vector<std::vector<size_t>> runnable_of(plan.variants.size());
  for (size_t i = 0; i < context.tests.size(); ++i) {
    const prepared_test& t = context.tests[i];
    if (t.build) {
      const evaluation e =
          evaluate_build(t.spec, result.build_ok, result.build_log, nothing_submitted ? result.missing_files : none);
      result.tests[i] = scored_test(t.spec, e);
      continue;
    }
    const size_t which = plan.variant_of.at(t.student_files);
    const std::optional<std::string> why = why_not_run(plan.variants[which], build, in_kit);
    if (why) {
      result.tests[i] = failed_test(t.spec, *why);
    } else {
      runnable_of[which].push_back(i);
    }
  }
  return runnable_of;
}

double cpu_seconds(const rusage& u) {
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

// GRADER_TIMING=1: where the time of one grading went, on stderr.
void print_timing(const std::string& label, const grading_result& result, const stage_times& stages,
                  const student_build& build, const link_plan& plan, const batch_times& batches) {
  double driver_s = 0, batches_s = 0, comparisons_s = 0;
  for (const test_result& t : result.tests) driver_s += t.wall_s;
  for (size_t b = 0; b < batches.run_s.size(); ++b) {
    batches_s += batches.run_s[b];
    comparisons_s += batches.compare_s[b];
  }
  for (const auto& [file, step] : build.compiled) std::fprintf(stderr, "  compile %s %.2f s\n", file.c_str(), step.wall_s);
  for (const variant& v : plan.variants)
    std::fprintf(stderr, "  link %s %.2f s\n", files_text(v.files, "+").c_str(), v.linked.wall_s);
  std::fprintf(stderr,
               "grader timing: %s: intake %.2f s, compile %.2f s, link %.2f s, tests %.2f s (%zu sandboxes of "
               "%.2f s in all, the driver runs in them %.2f s; comparisons %.2f s), total %.2f s\n",
               label.c_str(), stages.intake, stages.compiled - stages.intake, stages.built - stages.compiled,
               result.execution_time - stages.built, batches.run_s.size(), batches_s, driver_s, comparisons_s,
               result.execution_time);
  rusage self{}, children{};
  ::getrusage(RUSAGE_SELF, &self);
  ::getrusage(RUSAGE_CHILDREN, &children);
  std::fprintf(stderr, "grader timing: CPU of the grader so far %.2f s (%ld page faults), of its programs %.2f s\n",
               cpu_seconds(self), self.ru_minflt, cpu_seconds(children));
}

}  // namespace

grading_result grade_submission(const grading_context& context, const fs::path& submission, const std::string& label,
                                const fs::path& image_dir, const fs::path& work_base, int jobs) {
  const auto start = clock::now();
  grading_result result = empty_result(context, label);
  temp_dir work(work_base, "grade-");
  stage_times stages;
  const std::optional<staged_submission> staged = take_in(context, submission, work.path(), result);
  if (!staged) {
    result.execution_time = seconds_since(start);
    return result;
  }
  stages.intake = seconds_since(start);
  const student_build build =
      staged->course_layout ? build_course_files(context, staged->dir, work.path(), jobs, result.build_log)
                            : build_student_files(context, staged->dir, work.path(), jobs, result.build_log);
  stages.compiled = seconds_since(start);
  link_plan plan = plan_variants(context, build);
  const bool linked = link_variants(plan, context, build, work.path(), jobs, result.build_log);
  result.build_ok = build.ok && linked;
  stages.built = seconds_since(start);
  make_folder(image_dir);
  const std::vector<std::vector<size_t>> runnable_of = score_tests_without_runs(context, plan, build, result);
  const std::vector<test_batch> batches = plan_batches(context, runnable_of, jobs);
  const batch_times times = run_batches(context, plan, batches, work.path(), image_dir, jobs, result);
  settle_mistakes(result.tests);
  // In the course layout no task file is a stub: a task whose function is missing is not graded.
  if (!staged->course_layout) forget_mistakes_of_stubs(result.tests, stub_files(context, staged->dir));
  result.execution_time = seconds_since(start);
  if (std::getenv("GRADER_TIMING")) print_timing(label, result, stages, build, plan, times);
  return result;
}

}  // namespace grader
