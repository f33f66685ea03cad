#include "rubric.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "evaluation/evaluation.h"
#include "common/points_text.h"

namespace grader {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// What one "error" of a metric is, for the credit column.
std::string error_unit(const std::string& metric) {
  if (metric == "coverage" || metric == "image") return "wrong pixels";
  if (metric == "matrix" || metric == "values") return "wrong values";
  if (metric == "boolean") return "wrong answers";
  if (metric == "throws") return "wrong outcomes";
  return "errors";
}

std::string credit_text(const test_spec& t) {
  if (is_build_test(t)) return "all or nothing: your files build";
  const std::string unit = error_unit(t.metric.kind);
  const double scale = t.metric.params.value("error_scale", 0.0);
  const std::string counted =
      scale > 0 ? " (a value off by d beyond the tolerance counts min(1, d / " + points_text(scale) + "))" : "";
  const std::string full = "full at " + (t.metric.full_credit_at <= 0 ? std::string("0") : "≤ " + points_text(t.metric.full_credit_at)) + " " + unit + counted;
  if (t.metric.zero_credit_at <= t.metric.full_credit_at + 1) return full + ", else none";
  return full + ", none at ≥ " + points_text(t.metric.zero_credit_at) + ", linear between";
}

std::string cell(std::string text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

}  // namespace

std::string rubric_begin_marker(const std::string& a) {
  return "<!-- rubric begin: generated from grader/rubrics/" + a + ".json and grader/tests/" + a +
         "/ by `build/bin/grader rubric " + a + " --handout assignments/" + a +
         "/README.md`; edit those, not this part -->";
}

std::string rubric_markdown(const rubric& r, const std::vector<test_spec>& tests, const std::string& a) {
  std::map<std::string, double> points;
  std::map<std::string, int> visible, hidden;
  for (const test_spec& t : tests) {
    const auto row = std::find_if(r.rows.begin(), r.rows.end(), [&](const rubric_row& x) { return x.id == t.rubric; });
    if (row == r.rows.end())
      throw spec_error(t.file.string() + ": \"rubric\": the row \"" + t.rubric + "\" is not in " + r.file.string());
    if (row->bonus != t.bonus)
      throw spec_error(t.file.string() + ": \"bonus\": the row \"" + t.rubric + "\" is " +
                       (row->bonus ? "a bonus row" : "not a bonus row") + " in " + r.file.string());
    points[t.rubric] += t.points;
    (t.visibility == visibility::visible ? visible : hidden)[t.rubric] += 1;
  }
  std::ostringstream md;
  md << "| Points | Row | Checked by | Tests |\n| --- | --- | --- | --- |\n";
  double total = 0, bonus = 0;
  for (const rubric_row& row : r.rows) {
    if (std::abs(points[row.id] - row.points) > 1e-6)
      throw spec_error(r.file.string() + ": the row \"" + row.id + "\" has " + points_text(row.points) +
                       " points, but its tests in grader/tests/" + a + " add up to " + points_text(points[row.id]));
    (row.bonus ? bonus : total) += row.points;
    md << "| " << (row.bonus ? "+" : "") << points_text(row.points) << " | " << cell(row.title) << " | "
       << cell(row.checks) << " | " << visible[row.id] << " public, " << hidden[row.id] << " hidden |\n";
  }
  md << "| **" << points_text(total) << "**" << (bonus > 0 ? " + " + points_text(bonus) + " bonus" : "")
     << " | | | |\n\n";
  for (const rubric_convention& c : r.conventions) {
    if (c.by_model) {
      md << "A solution that follows " << c.title << " (`" << c.id << "`) is recognised and scored against it: it "
         << (c.accept ? std::string("loses nothing")
                      : "keeps at least " + points_text(100 * (1 - c.share)) + "% of each test's points where it shows")
         << " (`conventions` in `grader/rubrics/" << a << ".json`). " << c.feedback << "\n\n";
      continue;
    }
    md << "Of the row \"" << c.row << "\", " << c.title << " is worth "
       << (c.points <= 0 ? std::string("no points") : points_text(c.points) + " points")
       << " (`conventions` in `grader/rubrics/" << a << ".json`): " << c.feedback << "\n\n";
  }

  md << "The public tests (run them with `build/bin/grader selftest " << a
     << "`; the hidden ones check further cases of the same rows):\n\n"
     << "| Test | Points | What it checks | Credit |\n| --- | --- | --- | --- |\n";
  for (const test_spec& t : tests) {
    if (t.visibility != visibility::visible) continue;
    md << "| `" << t.id << "` | " << points_text(t.points) << " | " << cell(t.name) << " | " << cell(credit_text(t))
       << " |\n";
  }
  return md.str();
}

std::string handout_with_rubric(const std::string& handout, const std::string& section, const fs::path& file) {
  const std::string begin_prefix = "<!-- rubric begin";
  const size_t begin = handout.find(begin_prefix);
  const size_t end = handout.find(rubric_end_marker);
  if (begin == std::string::npos || end == std::string::npos || end < begin)
    throw spec_error(file.string() + ": no rubric markers (a line starting \"" + begin_prefix + "\" and a line \"" +
                     rubric_end_marker + "\" after it)");
  return handout.substr(0, begin) + section + handout.substr(end);
}

}  // namespace grader
