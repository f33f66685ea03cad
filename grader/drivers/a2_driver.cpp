// The A2 driver: `a2_driver <input.json> <out-dir>` (driver_io.h). Input kinds "call"
// (insideTriangle, count_inside), "screen_triangles" and "scene" (scene_input.h).
#include <algorithm>
#include <numeric>
#include <random>

#include "a2.h"
#include "driver_io.h"
#include "scene_input.h"

namespace {

using driver::json;

// The calls of an insideTriangle or count_inside test. Each call asks about one point and one
// triangle (insideTriangle) or several (count_inside: how many contain it); every such question
// of the test is asked twice, all of them in an order drawn at run time, and the answers put back
// in the calls' order. So an insideTriangle that remembers earlier calls cannot learn from their
// order which question comes next (count_inside's triangles of one point one after another), and
// one whose answer to a question changes gets that call wrong.
json inside_calls(const json& input) {
  const std::string function = input.at("function").get<std::string>();
  const json calls = input.contains("calls") ? input["calls"] : json::array({input.at("args")});
  struct question {
    float x, y;
    driver::triangle3 t;
  };
  std::vector<question> questions;
  std::vector<size_t> first{0};  // call c asks questions first[c] .. first[c + 1] - 1
  for (const json& a : calls) {
    const float x = driver::number(a.at(0)), y = driver::number(a.at(1));
    if (function == "insideTriangle") {
      questions.push_back({x, y, driver::triangle(a.at(2))});
    } else {
      if (!a.at(2).is_array()) throw driver::input_error("expected a list of triangles, got " + a.at(2).dump());
      for (const json& t : a.at(2)) questions.push_back({x, y, driver::triangle(t)});
    }
    first.push_back(questions.size());
  }
  std::vector<size_t> order(2 * questions.size());  // asking k asks question k / 2
  std::iota(order.begin(), order.end(), size_t(0));
  std::mt19937_64 random(std::random_device{}());
  std::shuffle(order.begin(), order.end(), random);
  std::vector<json> answers(order.size());  // {"value": bool} or {"threw": ...}
  for (size_t k : order) {
    const question& q = questions[k / 2];
    answers[k] = driver::guarded([&] { return json(insideTriangle(q.x, q.y, q.t.v)); });
  }
  json results = json::array();
  for (size_t c = 0; c + 1 < first.size(); ++c) {
    json result{{"value", function == "insideTriangle" ? json() : json(0)}};
    for (size_t q = first[c]; q < first[c + 1] && !result.contains("threw"); ++q) {
      const json& once = answers[2 * q];
      const json& twice = answers[2 * q + 1];
      if (once.contains("threw")) {
        result = once;
      } else if (twice.contains("threw")) {
        result = twice;
      } else if (once != twice) {
        result = json{{"threw", "not an exception: insideTriangle answered true once and false once when the grader "
                                "asked it the same question twice (it asks each question twice, in a random order; "
                                "the answer must depend on the arguments only)"}};
      } else if (function == "insideTriangle") {
        result = once;
      } else {
        result["value"] = result["value"].get<int>() + (once["value"].get<bool>() ? 1 : 0);
      }
    }
    results.push_back(result);
  }
  return json{{"kind", "call"}, {"function", function}, {"results", results}};
}

}  // namespace

int main(int argc, char** argv) {
  return driver::main(argc, argv, [](const json& input, const std::filesystem::path& out) {
    const std::string kind = input.at("kind").get<std::string>();
    if (kind == "call") {
      const std::string function = input.at("function").get<std::string>();
      if (function == "insideTriangle" || function == "count_inside") return inside_calls(input);
      throw driver::input_error("a2 has no function \"" + function + "\"");
    }
    if (kind == "screen_triangles") return driver::draw_screen_triangles(input, out);
    if (kind == "scene") return driver::draw_scene(input, out);
    if (kind == "build") return json{{"kind", "build"}};
    throw driver::input_error("a2 tests have input kind \"call\", \"screen_triangles\" or \"scene\", not \"" + kind +
                              "\"");
  });
}
