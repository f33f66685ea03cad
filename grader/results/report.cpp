#include "report.h"
#include "common/points_text.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/atomic_file.h"
#include "scoring.h"

namespace grader {
namespace fs = std::filesystem;

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = unsigned(uint8_t(bytes[i])) << 16 | unsigned(uint8_t(bytes[i + 1])) << 8 | uint8_t(bytes[i + 2]);
    out += table[v >> 18];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += table[v & 63];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const unsigned v = unsigned(uint8_t(bytes[i])) << 16 | (two ? unsigned(uint8_t(bytes[i + 1])) << 8 : 0u);
    out += table[v >> 18];
    out += table[(v >> 12) & 63];
    out += two ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

namespace {

std::string embedded_image(const fs::path& png, const std::string& caption) {
  std::string html = "<figure><figcaption>" + html_escape(caption) + "</figcaption>";
  std::ifstream in(png, std::ios::binary);
  if (!in) return html + "<p class=missing>(no image)</p></figure>";
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return html + "<img alt=\"" + html_escape(caption) + "\" src=\"data:image/png;base64," + base64(bytes.str()) +
         "\"></figure>";
}

const char* style = R"(
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 70em; padding: 0 1em; color: #222; }
h1 { font-size: 1.6em; } h2 { font-size: 1.2em; margin-top: 2em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; width: 100%; } th, td { text-align: left; padding: .3em .6em; border-bottom: 1px solid #eee; }
td.num { font-variant-numeric: tabular-nums; white-space: nowrap; }
.passed { color: #1a7f37; font-weight: bold; } .failed { color: #c62828; font-weight: bold; }
pre { background: #f6f8fa; padding: .8em; overflow-x: auto; white-space: pre-wrap; font-size: .9em; }
.badge { font-size: .75em; background: #eee; border-radius: .3em; padding: .1em .4em; margin-left: .5em; color: #555; }
.mistake { background: #fff4e5; border-left: 4px solid #f0a020; padding: .5em .8em; }
figure { display: inline-block; margin: .5em 1em .5em 0; vertical-align: top; }
figure img { image-rendering: pixelated; min-width: 192px; max-width: 100%; border: 1px solid #ccc; }
figcaption { font-size: .85em; color: #555; }
.missing { color: #999; }
)";

}  // namespace

std::string report_html(const grading_result& result, const assignment_info& assignment) {
  const std::vector<std::string> numbers = test_numbers(result, assignment);
  const double score = total_score(result), max = max_points(result);
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=en><head><meta charset=utf-8><title>" << html_escape(result.assignment) << ": "
       << points_text(score) << " / " << points_text(max) << "</title><style>" << style << "</style></head><body>\n";
  html << "<h1>" << html_escape(result.assignment) << ": " << points_text(score) << " / " << points_text(max) << " points</h1>\n";
  html << "<p>Submission <code>" << html_escape(result.submission) << "</code>, graded in "
       << points_text(std::round(result.execution_time * 10) / 10) << " s; your code ran in a sandbox ("
       << html_escape(result.sandbox) << " mode"
       << (result.sandbox_limits.empty() ? "" : "; limits: " + html_escape(result.sandbox_limits)) << ").</p>\n";
  if (!result.missing_files.empty()) {
    html << "<p>Not in your submission, so the untouched stub was graded:";
    for (const std::string& f : result.missing_files) html << " <code>" << html_escape(f) << "</code>";
    html << "</p>\n";
  }
  if (!result.unknown_files.empty()) {
    html << "<p>Ignored (not task files of " << html_escape(result.assignment) << "):";
    for (const std::string& f : result.unknown_files) html << " <code>" << html_escape(f) << "</code>";
    html << "</p>\n";
  }
  if (!result.build_log.empty()) html << "<h2>Build</h2>\n<pre>" << html_escape(result.build_log) << "</pre>\n";

  html << "<h2>Tests</h2>\n<table><tr><th>#</th><th>Test</th><th>Points</th><th>Result</th></tr>\n";
  for (size_t i = 0; i < result.tests.size(); ++i) {
    const test_result& t = result.tests[i];
    html << "<tr><td class=num>" << numbers[i] << "</td><td><a href=\"#test-" << i << "\">" << html_escape(t.spec.name)
         << "</a>";
    if (t.spec.bonus) html << "<span class=badge>bonus</span>";
    if (t.spec.visibility != visibility::visible) {
      html << "<span class=badge>" << html_escape(to_string(t.spec.visibility)) << " on Gradescope</span>";
    }
    html << "</td><td class=num>" << points_text(t.score) << " / " << points_text(t.spec.points) << "</td><td class=" << to_string(t.status)
         << ">" << to_string(t.status) << "</td></tr>\n";
  }
  html << "</table>\n";

  for (size_t i = 0; i < result.tests.size(); ++i) {
    const test_result& t = result.tests[i];
    html << "<h2 id=\"test-" << i << "\">" << numbers[i] << " " << html_escape(t.spec.name)
         << " <span class=" << to_string(t.status) << ">" << points_text(t.score) << " / " << points_text(t.spec.points) << "</span></h2>\n";
    if (t.spec.visibility == visibility::hidden) {
      // As on Gradescope, a hidden test shows nothing of its input or feedback to students; the
      // instructor finds it in results.json.
      html << "<p class=missing>A hidden test: its feedback is in results.json, for instructors.</p>\n";
      continue;
    }
    if (t.mistake)
      html << "<p class=mistake>Classic mistake recognised: <b>" << html_escape(*t.mistake) << "</b></p>\n";
    if (!t.output.empty()) html << "<pre>" << html_escape(t.output) << "</pre>\n";
    for (const image_triple& images : t.images) {
      html << "<div>" << embedded_image(images.yours, "Yours") << embedded_image(images.expected, "Expected")
           << embedded_image(images.difference, "Difference") << "</div>\n";
    }
  }
  html << "</body></html>\n";
  return html.str();
}

void write_report(const fs::path& out, const grading_result& result, const assignment_info& assignment) {
  write_file_atomic(out / "report.html", report_html(result, assignment));
}

}  // namespace grader
