#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace grader {

// Points as a person writes them: "2.5", "0.25", "45".
inline std::string points_text(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

// A score as printed for people: to two decimals ("47.34"); files keep the full value.
inline std::string score_text(double value) { return points_text(std::round(value * 100) / 100); }

}  // namespace grader
