#include "evaluation/metrics/metric_coverage.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "evaluation/data/functions.h"
#include "evaluation/metrics/shared_edges.h"

namespace grader {

namespace {

float max_diff(const float* a, const float* b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}
bool black(const float* c) { return std::max({c[0], c[1], c[2]}) <= 0.5f; }

}  // namespace

std::string pixel_summary(const pixel_report& r, double errors, const std::string& not_counted_reason) {
  std::string s =
      fmt::format("{} pixels wrong: {} missing, {} extra, {} wrong colour", errors, r.missing, r.extra, r.wrong_colour);
  if (r.wrong_depth) s += fmt::format(", {} wrong depth", r.wrong_depth);
  if (r.drawn_twice) s += fmt::format(", {} drawn twice", r.drawn_twice);
  if (r.not_counted) s += fmt::format("; {} pixels not counted ({})", r.not_counted, not_counted_reason);
  return s;
}

metric_outcome compare_coverage(const test_spec& test, const image_data& yours, const image_data& expected,
                                const coverage_map& geometry, bool check_geometry, bool check_depth) {
  const float threshold = float(param(test.metric, "colour_threshold", 1.0));
  const bool depth = check_depth && test.metric.params.contains("depth_tolerance") && geometry.samples == 1;
  const double depth_tolerance = param(test.metric, "depth_tolerance", 0);
  pixel_report r;
  r.width = expected.width;
  r.height = expected.height;
  r.status.assign(size_t(r.width) * r.height, pixel_status::agree);
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      const size_t p = geometry.at(x, y);
      pixel_status& s = r.status[p];
      if (geometry.ambiguous[p]) {
        s = pixel_status::not_counted;
        ++r.not_counted;
        continue;
      }
      const float* e = expected.rgb(x, y);
      const float* c = yours.rgb(x, y);
      if (check_geometry && max_diff(e, geometry.color[p].data()) > std::max(threshold, 0.5f)) {
        s = pixel_status::not_counted;
        ++r.not_counted;
        ++r.grader_disagreements;
        continue;
      }
      if (max_diff(c, e) <= threshold) {
        if (depth && geometry.winner[p] >= 0) {
          const float ed = expected.depth[expected.index(x, y)], yd = yours.depth[yours.index(x, y)];
          if (!(std::abs(double(yd) - ed) <= depth_tolerance)) {
            s = pixel_status::wrong_depth;
            ++r.wrong_depth;
          }
        }
      } else if (black(c) && !black(e)) {
        s = pixel_status::missing;
        ++r.missing;
      } else if (black(e) && !black(c)) {
        s = pixel_status::extra;
        ++r.extra;
      } else {
        s = pixel_status::wrong_colour;
        ++r.wrong_colour;
      }
    }
  metric_outcome out;
  out.errors = r.missing + r.extra + r.wrong_colour + r.wrong_depth;
  std::optional<shared_edge_outcome> shared;
  if (check_depth && !geometry.on_shared_edge.empty()) {
    // insideTriangle is an upstream task's: unless the test names that task, the reference's is linked.
    const function_info* inside = find_function(test.assignment, "insideTriangle");
    const bool reference_inside_test =
        inside && std::find(test.tasks.begin(), test.tasks.end(), inside->task) == test.tasks.end();
    shared = check_shared_edges(geometry.on_shared_edge, yours, param(test.metric, "shared_edge_tolerance", 0.1),
                                out.errors == 0, reference_inside_test, r);
    out.errors += shared->errors;
    out.details += shared->details;
  }
  out.summary = pixel_summary(r, out.errors,
                              fmt::format("a sample within {} pixel of an edge, or a depth tie",
                                          param(test.metric, "ambiguous_distance", 1e-3)));
  if (depth) out.summary += fmt::format("; depth tolerance {}", depth_tolerance);
  out.summary += fmt::format("; colour tolerance {} of 255 per channel", threshold);
  if (shared) out.summary += ";\n" + shared->summary;
  if (r.grader_disagreements)
    out.details += fmt::format(
        "  note: at {} pixels the reference's image and the geometry disagree; they are not "
        "counted (please tell your instructor)\n",
        r.grader_disagreements);
  out.pixels = std::move(r);
  return out;
}

}  // namespace grader
