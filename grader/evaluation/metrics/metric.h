#pragma once

// What every metric returns: a count of errors (what the test's full_credit_at and zero_credit_at
// are measured in), a one-line summary and the details a student reads.

#include <optional>
#include <string>
#include <vector>

#include "evaluation/data/test_spec.h"

namespace grader {

// Per pixel, for the image metrics' pictures.
enum class pixel_status : unsigned char { agree, missing, extra, wrong_colour, wrong_depth, not_counted };

struct pixel_report {
  int width = 0, height = 0;
  std::vector<pixel_status> status;  // index y * width + x, +y up
  int missing = 0, extra = 0, wrong_colour = 0, wrong_depth = 0, not_counted = 0;
  int drawn_twice = 0;           // charged by the exactly-once rule on shared edges (shared_edges.h)
  int grader_disagreements = 0;  // the reference and the geometry disagree (not counted; a note)
};

struct metric_outcome {
  double errors = 0;
  std::string summary;  // "3 of 16 entries differ"
  std::string details;  // tables, rasters (may be empty)
  std::optional<pixel_report> pixels;
};

// Full credit up to full_credit_at errors, none from zero_credit_at on, linear in between.
inline double credit(double errors, const metric_spec& m) {
  if (errors <= m.full_credit_at) return 1.0;
  if (errors >= m.zero_credit_at) return 0.0;
  return (m.zero_credit_at - errors) / (m.zero_credit_at - m.full_credit_at);
}

inline double param(const metric_spec& m, const char* name, double fallback) {
  return m.params.contains(name) && m.params[name].is_number() ? m.params[name].get<double>() : fallback;
}

}  // namespace grader
