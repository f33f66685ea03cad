// Functions extracted from an object alone (grader/toolchain/extract_functions.h), the wall of the
// course layout: only the kept functions stay global; main() and what they do not reach are
// dropped; what they reach (a helper, a template's copy) becomes their own and is never shared
// with, nor replaced by, another object's definition of the same name; the student's own classes
// they still call are named.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/temp_dir.h"
#include "sandbox/sandbox.h"
#include "toolchain/extract_functions.h"
#include "toolchain/symbols.h"

namespace fs = std::filesystem;

namespace {

// A course-style main.cpp: the task's function f, a helper and a template it uses, the student's
// own class (with a member defined elsewhere), and main().
const char* student_source = R"(
namespace rst {
struct rasterizer {
  explicit rasterizer(int w) : w(w) {}
  int width() const { return w; }
  int draw();  // in the student's rasterizer.cpp
  int w;
};
}  // namespace rst
template <class T> T square(T v) { return v * v; }
int helper(int x) { return x + 1; }
int f(int x) { return helper(square(x)); }
int g(int x) { rst::rasterizer r(x); return r.width() + r.draw(); }
int main() { return f(1) + g(2); }
)";

// The kit's side, with names of its own that are the student's too, defined otherwise.
const char* driver_source = R"(
#include <cstdio>
template <class T> T square(T v) { return v * v * v; }
int helper(int x) { return x + 100; }
int f(int x);
int main() { std::printf("%d %d\n", f(3), helper(square(2))); return 0; }
)";

void compile(const fs::path& source, const fs::path& object, const std::string& flags) {
  const std::string command = "c++ -std=c++17 -O0 " + flags + " -c " + source.string() + " -o " + object.string();
  REQUIRE(std::system(command.c_str()) == 0);
}

}  // namespace

TEST_CASE("extract_functions: only the kept function is global, and what it reaches is its own", "[toolchain][extract]") {
  grader::temp_dir dir("extract-test-");
  std::ofstream(dir.path() / "main.cpp") << student_source;
  std::ofstream(dir.path() / "driver.cpp") << driver_source;
  std::string flags;
  for (const std::string& flag : grader::extraction_flags()) flags += flag + " ";
  compile(dir.path() / "main.cpp", dir.path() / "main.o", flags);
  compile(dir.path() / "driver.cpp", dir.path() / "driver.o", "");
  const grader::sandbox& box = grader::sandbox::instance();

  const fs::path f_only = dir.path() / "f.o";
  const grader::build_step step = grader::extract_functions(dir.path() / "main.o", {"_Z1fi"}, f_only, box);
  INFO(step.log);
  REQUIRE(step.ok);
  const grader::object_symbols f = grader::read_symbols(f_only, box);
  CHECK(f.defined == std::set<std::string>{"_Z1fi"});
  CHECK(f.weak.empty());               // square<int>'s copy is f's own, in no COMDAT group
  CHECK(!f.named.count("main"));       // dropped
  CHECK(!f.named.count("_Z1gi"));      // not reached
  CHECK(grader::own_class_references(f).empty());

  // Linked with an object that defines helper and square<int> otherwise: no clash, and each side
  // keeps its own (f(3) = 3 * 3 + 1; the driver's helper(square(2)) = 8 + 100).
  const fs::path program = dir.path() / "program", printed = dir.path() / "printed.txt";
  const std::string link = "c++ " + (dir.path() / "driver.o").string() + " " + f_only.string() + " -o " + program.string();
  REQUIRE(std::system(link.c_str()) == 0);
  REQUIRE(std::system((program.string() + " > " + printed.string()).c_str()) == 0);
  std::ifstream in(printed);
  std::string line;
  std::getline(in, line);
  CHECK(line == "10 108");

  // g still calls the student's own rst::rasterizer::draw, defined in another of their files.
  const fs::path g_only = dir.path() / "g.o";
  REQUIRE(grader::extract_functions(dir.path() / "main.o", {"_Z1gi"}, g_only, box).ok);
  CHECK(grader::own_class_references(grader::read_symbols(g_only, box)) ==
        std::vector<std::string>{"rst::rasterizer::draw()"});
}
