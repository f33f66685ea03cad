#include "result_table.h"

#include <cmath>
#include <cstdio>
#include <iomanip>

#include "common/points_text.h"
#include "scoring.h"

namespace grader {

void print_result_table(std::ostream& os, const grading_result& r, const assignment_info& a,
                        const std::filesystem::path& out) {
  const std::vector<std::string> numbers = test_numbers(r, a);
  const double score = total_score(r), max = max_points(r);
  if (!r.layout_line.empty()) os << r.layout_line << "\n";
  for (size_t i = 0; i < r.tests.size(); ++i) {
    const test_result& t = r.tests[i];
    os << std::left << std::setw(6) << numbers[i] << std::right << std::setw(6) << score_text(t.score) << " / "
       << std::left << std::setw(5) << points_text(t.spec.points) << std::setw(7) << to_string(t.status) << t.spec.name;
    if (t.mistake) os << "  [" << *t.mistake << "]";
    os << "\n";
  }
  os << "total " << score_text(score) << " / " << points_text(max) << " (" << r.sandbox
     << " sandbox, " << std::fixed << std::setprecision(1) << r.execution_time << " s)\n"
     << std::defaultfloat;
  if (!r.missing_files.empty()) {
    os << "missing (stub graded):";
    for (const std::string& f : r.missing_files) os << " " << f;
    os << "\n";
  }
  if (!r.unknown_files.empty()) {
    os << "ignored:";
    for (const std::string& f : r.unknown_files) os << " " << f;
    os << "\n";
  }
  os << "results: " << (out / "results.json").string() << "\nreport:  " << (out / "report.html").string() << "\n";
}

}  // namespace grader
