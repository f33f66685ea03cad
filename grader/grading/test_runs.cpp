#include "test_runs.h"

#include <algorithm>
#include <chrono>

#include "common/job_pool.h"
#include "results/scoring.h"
#include "sandbox/driver_batch.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

using clock = std::chrono::steady_clock;

double seconds_since(clock::time_point start) { return std::chrono::duration<double>(clock::now() - start).count(); }

std::string excerpt(const std::string& text, size_t max_bytes, bool truncated) {
  if (text.empty()) return "";
  std::string cut = text.size() > max_bytes ? text.substr(0, max_bytes) : text;
  if (truncated || text.size() > max_bytes) cut += "\n... (cut)";
  return cut;
}

// A run that did not end well: what happened, and what it wrote.
test_result failed_run(const prepared_test& t, const driver_run& run, const std::string& note) {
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

evaluation evaluated(const prepared_test& t, const fs::path& out, const fs::path& image_dir) {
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
  return e;
}

// A test's result from its run: what went wrong in it, or the comparison of its outputs in `out`.
// `note` says which of the student's files the variant linked beyond those the test names.
test_result scored_run(const prepared_test& t, const driver_run& run, const fs::path& out, const std::string& note,
                       const fs::path& image_dir) {
  if (run.outcome.what == sandbox_outcome::kind::not_started) {
    throw grader_fault("the test " + t.spec.id + " could not be run: " + run.outcome.describe());
  }
  if (!run.outcome.ok()) return failed_run(t, run, note);
  const evaluation e = evaluated(t, out, image_dir);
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

// A test's cost, for balancing: its expected outputs' size (the run writes as much, and the
// comparison reads both), plus the cost of a run of its own.
double cost_of(const prepared_test& t) {
  double bytes = 1e5;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(t.expected, error)) bytes += double(entry.file_size(error));
  return bytes;
}

}  // namespace

std::vector<test_batch> plan_batches(const grading_context& context,
                                     const std::vector<std::vector<size_t>>& runnable_of, int jobs) {
  std::vector<test_batch> batches;
  for (size_t which = 0; which < runnable_of.size(); ++which) {
    std::vector<std::pair<double, size_t>> tests;
    for (size_t i : runnable_of[which]) tests.push_back({cost_of(context.tests[i]), i});
    std::stable_sort(tests.begin(), tests.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    const size_t first = batches.size();
    for (size_t b = 0; b < std::min(tests.size(), size_t(std::max(jobs, 1))); ++b) batches.push_back({which, {}});
    for (const auto& [cost, i] : tests) {  // each to the cheapest batch of its variant so far
      test_batch* cheapest = &batches[first];
      for (size_t b = first; b < batches.size(); ++b) cheapest = batches[b].cost < cheapest->cost ? &batches[b] : cheapest;
      cheapest->tests.push_back(i);
      cheapest->cost += cost;
    }
  }
  for (test_batch& b : batches) std::sort(b.tests.begin(), b.tests.end());
  // The longest batches first, so that the last one does not start late.
  std::stable_sort(batches.begin(), batches.end(), [](const test_batch& a, const test_batch& b) { return a.cost > b.cost; });
  return batches;
}

batch_times run_batches(const grading_context& context, const link_plan& plan, const std::vector<test_batch>& batches,
                        const fs::path& work, const fs::path& image_dir, int jobs, grading_result& result) {
  batch_times times;
  times.run_s.resize(batches.size());
  times.compare_s.resize(batches.size());
  parallel_for(batches.size(), jobs, [&](size_t b) {
    const auto began = clock::now();
    const variant& v = plan.variants[batches[b].variant];
    std::vector<batch_job> runs;
    for (size_t i : batches[b].tests) {
      const prepared_test& t = context.tests[i];
      runs.push_back({std::to_string(i), driver_input(t.spec.input, t.spec.id), {t.spec.time_limit_s, context.kit->sanitize}});
    }
    const fs::path root = work / "runs" / std::to_string(b);
    const std::vector<driver_run> done = run_driver_batch(v.binary, root, runs, *context.box);
    times.run_s[b] = seconds_since(began);
    for (size_t k = 0; k < runs.size(); ++k) {
      const size_t i = batches[b].tests[k];
      result.tests[i] = scored_run(context.tests[i], done[k], root / runs[k].name / "out", v.note, image_dir);
    }
    times.compare_s[b] = seconds_since(began) - times.run_s[b];
  });
  return times;
}

}  // namespace grader
