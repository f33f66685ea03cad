#include "evaluation/metrics/metric_boolean.h"

#include <fmt/format.h>

#include "evaluation/data/geometry.h"

namespace grader {

using nlohmann::json;

bool ambiguous_point_call(const json& input, size_t i, double distance) {
  const std::string f = input.value("function", "");
  const json& a = call_args(input, i);
  screen_triangle t;
  double x, y;
  if (f == "insideTriangle") {
    t = triangle_from_vertices(a.at(2));
    x = a.at(0).get<double>();
    y = a.at(1).get<double>();
  } else if (f == "point_in_triangle") {
    for (int k = 0; k < 3; ++k)
      t.v[k] = Eigen::Vector3d(a.at(k + 1).at(0).get<double>(), a.at(k + 1).at(1).get<double>(), 0);
    x = a.at(0).at(0).get<double>();
    y = a.at(0).at(1).get<double>();
  } else {
    return false;
  }
  return t.edge_distance(x, y) <= distance;
}

metric_outcome compare_booleans(const test_spec& test, const std::vector<call_result>& yours,
                                const std::vector<call_result>& expected) {
  const bool has_distance = test.metric.params.contains("ambiguous_distance");
  const double distance = param(test.metric, "ambiguous_distance", 0);
  metric_outcome out;
  size_t counted = 0, skipped = 0, shown = 0;
  for (size_t i = 0; i < expected.size(); ++i) {
    if (has_distance && ambiguous_point_call(test.input, i, distance)) {
      ++skipped;
      continue;
    }
    ++counted;
    const call_result& e = expected[i];
    const call_result& y = yours[i];
    std::string problem;
    if (e.threw != y.threw) {
      problem =
          y.threw ? "your code threw: " + y.message : "returned a value; the reference throws (" + e.message + ")";
    } else if (!e.threw && (!y.value.is_boolean() || y.value != e.value)) {
      problem = fmt::format("yours {}, expected {}", short_dump(y.value), short_dump(e.value));
    }
    if (problem.empty()) continue;
    ++out.errors;
    if (shown++ < 8) out.details += "  " + show_call(test.input, i) + ": " + problem + "\n";
  }
  if (shown > 8) out.details += fmt::format("  ... and {} more\n", shown - 8);
  out.summary = fmt::format("{} of {} answers differ", out.errors, counted);
  if (skipped) out.summary += fmt::format(" ({} points within {} of an edge not counted)", skipped, distance);
  return out;
}

metric_outcome compare_throws(const test_spec& test, const std::vector<call_result>& yours,
                              const std::vector<call_result>& expected) {
  metric_outcome out;
  for (size_t i = 0; i < expected.size(); ++i) {
    const call_result& e = expected[i];
    const call_result& y = yours[i];
    if (e.threw == y.threw) continue;
    ++out.errors;
    out.details +=
        "  " + show_call(test.input, i) + ": " +
        (e.threw ? "returned " + short_dump(y.value) + "; it must throw (the reference says: " + e.message + ")"
                 : "threw \"" + y.message + "\"; it must return a value here") +
        "\n";
  }
  out.summary = fmt::format("{} of {} calls {}", out.errors, expected.size(),
                            out.errors ? "did not throw or return as required" : "behave as required");
  return out;
}

}  // namespace grader
