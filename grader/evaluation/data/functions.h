#pragma once

// The task functions a test of input kind "call" may name, with their arguments and results, as
// the drivers implement them (grader/drivers/<a>_driver.cpp). test_spec.cpp validates calls
// against this table; mistakes.cpp and the metrics read arguments by it.

#include <string>
#include <vector>

namespace grader {

enum class arg_kind {
  number,     // 1.5
  integer,    // 3
  vec2,       // [x, y]
  vec3,       // [x, y, z]
  triangle,   // [[x, y, z], [x, y, z], [x, y, z]]
  triangles,  // [triangle, ...]
  numbers,    // [1, 2, 3, ...]
  points3,    // [[x, y, z], ...]
  texture,    // "checker": the name of a texture the driver generates (a3_textures.h)
};

enum class result_kind { number, integer, boolean, vec3, matrix3, matrix4, numbers, points3 };

struct function_info {
  std::string assignment;  // "a0" ... "a3"
  std::string name;        // as called by the driver
  std::string task;        // the task id whose file defines it
  std::vector<arg_kind> args;
  result_kind result;
  int angle_arg = -1;     // index of an angle in degrees (for the degrees / transposed mistakes)
  std::string signature;  // for messages
};

// Every callable function; nullptr when `name` is not one of `assignment`'s.
const function_info* find_function(const std::string& assignment, const std::string& name);
const std::vector<function_info>& all_functions();

std::string to_string(arg_kind k);  // "a number", "[x, y]", ...

}  // namespace grader
