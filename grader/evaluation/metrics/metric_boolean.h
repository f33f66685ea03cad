#pragma once

// "boolean": true / false per call; errors = calls that differ. With ambiguous_distance, a call
// asking whether a point is in a triangle (insideTriangle, point_in_triangle) is not counted when
// the point lies within that distance of the triangle's edges.
// "throws": errors = calls that threw where the reference returned, or returned where it threw.

#include "evaluation/data/call_results.h"
#include "evaluation/metrics/metric.h"

namespace grader {

metric_outcome compare_booleans(const test_spec& test, const std::vector<call_result>& yours,
                                const std::vector<call_result>& expected);
metric_outcome compare_throws(const test_spec& test, const std::vector<call_result>& yours,
                              const std::vector<call_result>& expected);

// Whether call i of a point-in-triangle test asks about a point within `distance` of an edge.
bool ambiguous_point_call(const nlohmann::json& input, size_t i, double distance);

}  // namespace grader
