#include "evaluation/metrics/metric_matrix.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace grader {

namespace {

using nlohmann::json;

// Flattens numbers (null, as NaN is written, becomes NaN); `shape` describes the nesting.
void flatten(const json& j, std::vector<double>& out, std::string& shape, int depth = 0) {
  if (j.is_array() && depth < 4) {  // deeper nesting is no result of a task function
    shape += "[" + std::to_string(j.size());
    for (const json& x : j) flatten(x, out, shape, depth + 1);
    shape += "]";
  } else if (j.is_number()) {
    out.push_back(j.get<double>());
  } else if (j.is_boolean()) {
    out.push_back(j.get<bool>() ? 1 : 0);
  } else {
    out.push_back(std::numeric_limits<double>::quiet_NaN());
  }
}

std::string number(double x) {
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (std::abs(x) < 5e-7) x = 0;
  return fmt::format("{:.6g}", x);
}

size_t out_of(const std::vector<bool>& bad) { return size_t(std::count(bad.begin(), bad.end(), true)); }

bool is_matrix(const json& j) { return j.is_array() && !j.empty() && j[0].is_array(); }

// Rows of yours | expected, '*' after a differing entry.
std::string show_matrices(const json& yours, const json& expected, const std::vector<bool>& bad) {
  std::string out;
  const size_t rows = expected.size(), cols = expected[0].size();
  size_t k = 0;
  out += fmt::format("      {:<{}}  expected\n", "yours", cols * 11 + 2);
  for (size_t r = 0; r < rows; ++r) {
    std::string a = "    [", b = "[";
    for (size_t c = 0; c < cols; ++c, ++k) {
      double y = std::numeric_limits<double>::quiet_NaN();
      if (r < yours.size() && yours[r].is_array() && c < yours[r].size() && yours[r][c].is_number())
        y = yours[r][c].get<double>();
      a += fmt::format("{:>10}{}", number(y), k < bad.size() && bad[k] ? "*" : " ");
      b += fmt::format("{:>10} ", expected[r][c].is_number() ? number(expected[r][c].get<double>()) : "NaN");
    }
    out += a + "]  " + b + "]\n";
  }
  return out;
}

std::string show_values(const std::vector<double>& v, size_t limit = 12) {
  std::string out = "(";
  for (size_t i = 0; i < v.size() && i < limit; ++i) out += (i ? ", " : "") + number(v[i]);
  if (v.size() > limit) out += fmt::format(", ... {} values", v.size());
  return out + ")";
}

struct tolerance {
  double abs = 0, rel = 0;
  bool homogeneous_scale = false;  // any positive multiple of the expected values is right
  // 0: a value beyond the tolerance is one error. Else it counts by how far beyond it is, d:
  // min(1, d / error_scale) errors, so that an output off by a small constant keeps most points.
  double error_scale = 0;
  // 0: every number compared. Else, of a list of points, only each point's first `components`
  // (2: x and y of (x, y, z)); the others are ignored.
  size_t components = 0;
};

std::string components_note(const tolerance& tol) {
  if (tol.components == 0) return "";
  static const char* const names[] = {"x", "x and y", "x, y and z"};
  return tol.components <= 3 ? fmt::format("; of each point only {} compared", names[tol.components - 1])
                             : fmt::format("; of each point only the first {} numbers compared", tol.components);
}

// One call compared: the numbers (flattened), which of them are wrong, how many errors they
// count, and what is wrong in words.
struct call_comparison {
  std::vector<double> ev, yv;
  size_t point_size = 0;  // of a list of points, the numbers in each
  std::vector<bool> bad;
  size_t wrong = 0;   // values beyond the tolerance
  double errors = 0;  // what they count (error_scale)
  std::string problem;
};

// The positive multiple of the expected values that is closest to yours (least squares), or 1.
double best_scale(const std::vector<double>& ev, const std::vector<double>& yv) {
  double ee = 0, ye = 0;
  for (size_t k = 0; k < ev.size(); ++k) {
    ee += ev[k] * ev[k];
    ye += yv[k] * ev[k];
  }
  return ee > 0 && std::isfinite(ye) && ye / ee > 0 ? ye / ee : 1;
}

// Two results of the same shape, value by value.
void compare_values(call_comparison& c, const tolerance& tol, bool matrix) {
  const double s = tol.homogeneous_scale ? best_scale(c.ev, c.yv) : 1;
  c.bad.assign(c.ev.size(), false);
  size_t compared = 0;
  for (size_t k = 0; k < c.ev.size(); ++k) {
    if (tol.components && c.point_size && k % c.point_size >= tol.components) continue;
    ++compared;
    const double target = s * c.ev[k];
    const double allowed = s * tol.abs + tol.rel * std::abs(target), off = std::abs(c.yv[k] - target);
    if (std::isfinite(c.yv[k]) && off <= allowed) continue;
    c.bad[k] = true;
    ++c.wrong;
    c.errors += !std::isfinite(c.yv[k]) || tol.error_scale <= 0 ? 1.0 : std::min(1.0, (off - allowed) / tol.error_scale);
  }
  if (c.wrong > 0)
    c.problem =
        fmt::format("{} of {} {} differ{}", c.wrong, compared, matrix ? "entries" : "values",
                    tol.homogeneous_scale ? " (any positive multiple of the expected matrix is accepted)" : "");
  for (size_t k = 0; k < c.yv.size(); ++k)
    if (!std::isfinite(c.yv[k])) {
      c.problem += "; your result has a NaN or infinite entry (null in output.json)";
      break;
    }
}

call_comparison compare_call(const call_result& e, const call_result& y, const tolerance& tol, bool matrix) {
  call_comparison c;
  std::string es, ys;
  if (!e.threw) flatten(e.value, c.ev, es);
  if (!e.threw && is_matrix(e.value)) c.point_size = e.value[0].size();
  if (e.threw && y.threw) return c;
  if (e.threw) {
    c.errors = 1;
    c.problem = "it returned a value; the reference throws here (" + e.message + ")";
  } else if (y.threw) {
    c.errors = double(std::max<size_t>(1, c.ev.size()));
    c.problem = "your code threw an exception: " + y.message;
  } else {
    flatten(y.value, c.yv, ys);
    if (ys != es || c.yv.size() != c.ev.size()) {
      c.errors = double(std::max<size_t>(1, c.ev.size()));
      c.problem = fmt::format("the result has the wrong shape: {} numbers, expected {}", c.yv.size(), c.ev.size());
    } else {
      compare_values(c, tol, matrix);
    }
  }
  return c;
}

// Many values (an image, box_filter_3x3(image, width, height)): the first few wrong ones, each
// by its pixel (x = column, y = row) where the width is known.
std::string show_wrong_values(const test_spec& test, size_t i, const call_comparison& c) {
  const json& args = call_args(test.input, i);
  const long width = test.input.value("function", "") == "box_filter_3x3" && args.size() == 3 &&
                             args[1].is_number_integer() && args[1].get<long>() > 0
                         ? args[1].get<long>()
                         : 0;
  std::string details;
  size_t listed = 0;
  for (size_t k = 0; k < c.ev.size() && listed < 6; ++k)
    if (c.bad[k]) {
      const std::string where =
          width ? fmt::format("pixel ({}, {})", long(k) % width, long(k) / width) : fmt::format("value {}", k);
      details += fmt::format("    {}: yours {}, expected {}\n", where, number(c.yv[k]), number(c.ev[k]));
      ++listed;
    }
  if (out_of(c.bad) > listed) details += fmt::format("    ... {} more\n", out_of(c.bad) - listed);
  return details;
}

// The lines of details of one wrong call: the call, the problem, and the numbers.
std::string show_wrong_call(const test_spec& test, size_t i, const call_result& e, const call_result& y,
                            const call_comparison& c) {
  std::string details = "  " + show_call(test.input, i) + ": " + c.problem + "\n";
  if (!e.threw && !y.threw && !c.yv.empty() && c.yv.size() == c.ev.size()) {
    if (is_matrix(e.value) && e.value.size() <= 12) {  // a matrix, or a list of points
      details += show_matrices(y.value, e.value, c.bad);
    } else if (c.ev.size() <= 12) {
      details += "    yours:    " + show_values(c.yv) + "\n    expected: " + show_values(c.ev) + "\n";
    } else {
      details += show_wrong_values(test, i, c);
    }
  } else if (!e.threw && !c.ev.empty() && c.ev.size() <= 16) {
    details += "    expected: " + show_values(c.ev, 16) + "\n";
  }
  return details;
}

}  // namespace

metric_outcome compare_numbers(const test_spec& test, const std::vector<call_result>& yours,
                               const std::vector<call_result>& expected) {
  const tolerance tol{param(test.metric, "abs_tolerance", 1e-5), param(test.metric, "rel_tolerance", 1e-4),
                      test.metric.params.value("homogeneous_scale", false), param(test.metric, "error_scale", 0),
                      size_t(param(test.metric, "components", 0))};
  const bool matrix = test.metric.kind == "matrix";
  metric_outcome out;
  size_t wrong_calls = 0, shown = 0;
  std::string details;
  for (size_t i = 0; i < expected.size(); ++i) {
    const call_comparison c = compare_call(expected[i], yours[i], tol, matrix);
    if (c.errors == 0) continue;
    out.errors += c.errors;
    ++wrong_calls;
    if (shown++ >= 4) continue;
    details += show_wrong_call(test, i, expected[i], yours[i], c);
  }
  if (shown > 4) details += fmt::format("  ... and {} more calls that differ\n", shown - 4);
  out.summary =
      wrong_calls == 0
          ? fmt::format("all {} calls match (tolerance {} + {} x |expected|{})", expected.size(), tol.abs, tol.rel,
                        components_note(tol))
          : tol.error_scale > 0
          ? fmt::format("{} of {} calls differ: {:.3g} errors (tolerance {} + {} x |expected|; a value d beyond it "
                        "counts min(1, d / {}) errors{})",
                        wrong_calls, expected.size(), out.errors, tol.abs, tol.rel, tol.error_scale,
                        components_note(tol))
          : fmt::format("{} of {} calls differ: {} wrong {} (tolerance {} + {} x |expected|{})", wrong_calls,
                        expected.size(), out.errors, matrix ? "entries" : "values", tol.abs, tol.rel,
                        components_note(tol));
  out.details = details;
  return out;
}

std::string show_call(const nlohmann::json& input, size_t i) {
  const std::string f = input.value("function", "?");
  const json& args = call_args(input, i);
  std::string s = f + "(";
  for (size_t k = 0; k < args.size(); ++k) {
    std::string a = args[k].dump();
    if (a.size() > 60) a = a.substr(0, 57) + "...";
    s += (k ? ", " : "") + a;
  }
  return s + ")";
}

}  // namespace grader
