#pragma once

#include <cstdio>
#include <string>

namespace grader {

// Points as a person writes them: "2.5", "0.25", "45".
inline std::string points_text(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

}  // namespace grader
