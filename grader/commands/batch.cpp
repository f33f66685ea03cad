#include "batch.h"
#include "common/points_text.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <mutex>
#include <set>
#include <stdexcept>

#include "common/atomic_file.h"
#include "grading/grade.h"
#include "results/gradebook.h"
#include "common/job_pool.h"
#include "results/scoring.h"
#include "grading/submission_output.h"
#include "common/temp_dir.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), ::tolower);
  return text;
}

// Valid UTF-8: each byte that is not part of a well-formed character becomes "%XX" (its value in
// hex), so that a name maps to the same text every time.
std::string valid_utf8(const std::string& name) {
  std::string text;
  for (size_t i = 0; i < name.size();) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    size_t length = c < 0x80                 ? 1
                    : c >= 0xC2 && c <= 0xDF ? 2
                    : c >= 0xE0 && c <= 0xEF ? 3
                    : c >= 0xF0 && c <= 0xF4 ? 4
                                             : 0;
    for (size_t k = 1; k < length; ++k) {
      const unsigned char next = i + k < name.size() ? static_cast<unsigned char>(name[i + k]) : 0;
      // The continuation bytes; no overlong forms, surrogates or code points above U+10FFFF.
      const unsigned char low = k == 1 && c == 0xE0 ? 0xA0 : k == 1 && c == 0xF0 ? 0x90 : 0x80;
      const unsigned char high = k == 1 && c == 0xED ? 0x9F : k == 1 && c == 0xF4 ? 0x8F : 0xBF;
      if (next < low || next > high) length = 0;
    }
    if (length == 0) {
      char escaped[4];
      std::snprintf(escaped, sizeof(escaped), "%%%02X", c);
      text += escaped;
      ++i;
    } else {
      text.append(name, i, length);
      i += length;
    }
  }
  return text;
}

}  // namespace

std::vector<batch_entry> list_submissions(const fs::path& folder) {
  std::vector<fs::path> paths;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.' || name == "__MACOSX") continue;
    const std::string extension = lower(entry.path().extension().string());
    if (entry.is_directory() || (entry.is_regular_file() && (extension == ".zip" || extension == ".cpp"))) {
      paths.push_back(entry.path());
    }
  }
  std::sort(paths.begin(), paths.end());
  std::vector<batch_entry> entries;
  // The batch's own files in <out> are no submission's name: such a submission gets another.
  std::set<std::string> used = {"gradebook.csv"};
  for (const fs::path& p : paths) {
    std::string name = valid_utf8(lower(p.extension().string()) == ".zip" ? p.stem().string() : p.filename().string());
    if (used.count(name)) name = valid_utf8(p.filename().string());
    while (used.count(name)) name += "_";
    used.insert(name);
    entries.push_back({p, name});
  }
  return entries;
}

namespace {

using clock = std::chrono::steady_clock;

double seconds_since(clock::time_point start) { return std::chrono::duration<double>(clock::now() - start).count(); }

// The results folder, created, with a killed run's leftovers removed; not inside the submissions'.
fs::path results_folder(const batch_options& options, const fs::path& folder) {
  make_folder(options.out);
  const fs::path results = fs::canonical(options.out);
  if (results == folder || results.string().rfind(folder.string() + "/", 0) == 0) {
    throw std::invalid_argument("--out must not be inside the folder of submissions");
  }
  remove_leftovers(results);
  return results;
}

// The submissions to grade: those without results.json (every one with --force).
std::vector<size_t> pending_submissions(const std::vector<batch_entry>& entries, const fs::path& results, bool force) {
  std::vector<size_t> pending;
  for (size_t i = 0; i < entries.size(); ++i) {
    if (force || !fs::exists(results / entries[i].name / "results.json")) pending.push_back(i);
  }
  return pending;
}

// Grades one submission into <results>/<name>/: the line the log shows for it.
std::string grade_entry(const grading_context& context, const batch_entry& entry, const fs::path& results,
                        const fs::path& work, double max) {
  const auto began = clock::now();
  const fs::path target = results / entry.name;
  if (!fs::exists(target / "results.json")) {
    std::error_code error;
    fs::remove_all(target, error);  // a half-graded folder of a killed run
  }
  const grading_result r = grade_into(context, entry.path, entry.path.filename().string(), target, work, 1);
  const double score = total_score(r);
  char seconds[32];
  std::snprintf(seconds, sizeof(seconds), "%.1f s", seconds_since(began));
  return entry.name + ": " + score_text(score) + " / " + points_text(max) + " (" + seconds +
         (r.build_ok ? "" : ", build errors") + ")";
}

// Grades the pending submissions, `jobs` at once; the grader's errors, one line each.
std::vector<std::string> grade_pending(const grading_context& context, const std::vector<batch_entry>& entries,
                                       const std::vector<size_t>& pending, const fs::path& results, double max,
                                       int jobs, std::ostream& log) {
  const std::unique_ptr<temp_dir> work_dir = make_work_dir();
  const fs::path work = work_dir->path();
  std::mutex print;
  size_t done = 0;
  std::vector<std::string> errors;
  parallel_for(pending.size(), jobs, [&](size_t k) {
    const batch_entry& entry = entries[pending[k]];
    std::string line;
    try {
      line = grade_entry(context, entry, results, work, max);
    } catch (const std::exception& e) {
      line = entry.name + ": GRADER ERROR: " + e.what();
      std::lock_guard<std::mutex> lock(print);
      errors.push_back(line);
    }
    std::lock_guard<std::mutex> lock(print);
    ++done;
    log << "[" << done << "/" << pending.size() << "] " << line << "\n" << std::flush;
  });
  return errors;
}

// The score table of every submission of the folder, and the mean of those graded.
void print_scores(const std::vector<gradebook_row>& rows, const std::vector<std::string>& names, double max,
                  const fs::path& results, clock::time_point start, std::ostream& out) {
  size_t width = 10;
  for (const std::string& n : names) width = std::max(width, n.size());
  out << std::left << std::setw(int(width)) << "submission"
      << "  score\n";
  double sum = 0;
  size_t graded = 0;
  for (const gradebook_row& row : rows) {
    out << std::left << std::setw(int(width)) << row.submission << "  "
        << (row.graded ? score_text(row.total) + " / " + points_text(max) : std::string("not graded"));
    if (!row.mistakes.empty()) {
      out << "  (";
      for (size_t i = 0; i < row.mistakes.size(); ++i) out << (i ? ", " : "") << row.mistakes[i];
      out << ")";
    }
    out << "\n";
    if (row.graded) {
      sum += row.total;
      ++graded;
    }
  }
  char mean[64];
  std::snprintf(mean, sizeof(mean), "%.2f", graded ? sum / double(graded) : 0.0);
  out << graded << " of " << rows.size() << " graded, mean " << mean << " / " << points_text(max) << "; "
      << (results / "gradebook.csv").string() << "; " << std::fixed << std::setprecision(1) << seconds_since(start)
      << " s\n";
}

}  // namespace

int run_batch(const manifest& kit, const batch_options& options, const sandbox& box, std::ostream& out,
              std::ostream& log) {
  if (!fs::is_directory(options.folder)) {
    throw std::invalid_argument("no such folder of submissions: " + options.folder.string());
  }
  const fs::path folder = fs::canonical(options.folder);
  const fs::path results = results_folder(options, folder);
  const std::vector<batch_entry> entries = list_submissions(folder);
  const std::vector<size_t> pending = pending_submissions(entries, results, options.force);
  log << "grader batch: " << entries.size() << " submissions in " << folder.string() << ", "
      << entries.size() - pending.size() << " already graded" << (options.force ? "" : " (--force grades them again)")
      << ", " << pending.size() << " to grade with " << options.jobs << " job(s)\n";

  const grading_context context =
      prepare_grading(kit, options.assignment, options.test_dirs, options.jobs, box, &log,
                      selection_filter(options.selection, kit, options.assignment, options.test_dirs));
  std::vector<test_spec> tests;
  for (const prepared_test& t : context.tests) tests.push_back(t.spec);
  const double max = max_points(tests);
  const auto start = clock::now();
  const std::vector<std::string> errors = grade_pending(context, entries, pending, results, max, options.jobs, log);
  std::vector<std::string> names;
  for (const batch_entry& e : entries) names.push_back(e.name);
  const std::vector<gradebook_row> rows = read_gradebook(results, names, tests);
  write_file_atomic(results / "gradebook.csv", gradebook_csv(rows, tests));
  print_scores(rows, names, max, results, start, out);
  for (const std::string& e : errors) log << e << "\n";
  return errors.empty() ? 0 : 3;
}

}  // namespace grader
