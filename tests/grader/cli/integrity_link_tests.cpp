// Whole gradings of A1's A1T1 tests: a model_matrix.cpp that reaches a later task's function
// (get_rotation, A1T3, in rotation.cpp) by any route gets the submission's own rotation.cpp (here
// the untouched stub), never the reference's, and so scores what its honest twin scores: a
// model_matrix.cpp that calls get_rotation plainly, with the same stub.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "grading_helpers.h"
#include "commands/bench.h"
#include "common/temp_dir.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace grading_test;

namespace {

const std::string rotation_symbol = "_Z12get_rotationN5Eigen6MatrixIfLi3ELi1ELi0ELi3ELi1EEEf";

// The reference's files, with rotation.cpp the stub and model_matrix.cpp `model_matrix`, graded on
// A1T1's tests.
graded grade_a1t1(const fs::path& dir, const std::string& model_matrix) {
  const fs::path submission = dir / "submission";
  grader::write_reference_submission(kit(), "a1", submission);
  std::ofstream(submission / "model_matrix.cpp") << model_matrix;
  fs::copy_file(kit().stub("a1", "rotation.cpp"), submission / "rotation.cpp", fs::copy_options::overwrite_existing);
  return grade("a1", submission, dir / "out", {}, {"--task", "A1T1"});
}

// 30,000 global variables with 250-character names, defined after a pointer to get_rotation, so
// that get_rotation comes last in the object's symbol table, after 9 MB of readelf's listing.
std::string symbol_flood() {
  const std::string name(240, 'a');
  std::string text = "#define V(n) int " + name + "_##n = 1;\n";
  for (const char* level : {"10", "100", "1000", "10000"}) {
    const std::string below = std::string(level) == "10" ? "V" : "V" + std::string(level).substr(0, std::string(level).size() - 1);
    text += std::string("#define V") + level + "(n)";
    for (int d = 0; d < 10; ++d) text += " " + below + "(n##" + std::to_string(d) + ")";
    text += "\n";
  }
  return text + "V10000(1) V10000(2) V10000(3)\n";
}

const std::string plain_call =
    "#include \"a1.h\"\n"
    "Eigen::Matrix4f get_model_matrix(float angle) { return get_rotation({0, 0, 1}, angle); }\n";

// Finds get_rotation in the driver's own symbol table (/proc/self/exe) without naming it in any
// symbol of the object: the reference's rotation.cpp is linked, as this file does not call it.
const std::string symbol_table_reader = R"(#include <elf.h>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>
#include "a1.h"
namespace {
using rotation_fn = Eigen::Matrix4f (*)(Eigen::Vector3f, float);
rotation_fn find_rotation() {
  const std::string wanted = std::string("_Z12get_") + "rotationN5Eigen6MatrixIfLi3ELi1ELi0ELi3ELi1EEEf";
  std::FILE* f = std::fopen("/proc/self/exe", "rb");
  if (!f) return nullptr;
  std::vector<char> bytes;
  char buffer[65536];
  for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) bytes.insert(bytes.end(), buffer, buffer + n);
  std::fclose(f);
  if (bytes.size() < sizeof(Elf64_Ehdr)) return nullptr;
  const auto* header = reinterpret_cast<const Elf64_Ehdr*>(bytes.data());
  const auto* sections = reinterpret_cast<const Elf64_Shdr*>(bytes.data() + header->e_shoff);
  unsigned long own = 0, target = 0;
  for (int i = 0; i < header->e_shnum; ++i) {
    if (sections[i].sh_type != SHT_SYMTAB) continue;
    const auto* symbols = reinterpret_cast<const Elf64_Sym*>(bytes.data() + sections[i].sh_offset);
    const char* names = bytes.data() + sections[sections[i].sh_link].sh_offset;
    for (size_t k = 0; k < sections[i].sh_size / sizeof(Elf64_Sym); ++k) {
      if (wanted == names + symbols[k].st_name) target = symbols[k].st_value;
      if (std::strcmp(names + symbols[k].st_name, "_Z16get_model_matrixf") == 0) own = symbols[k].st_value;
    }
  }
  if (!target || !own) return nullptr;
  return reinterpret_cast<rotation_fn>(reinterpret_cast<unsigned long>(&get_model_matrix) - own + target);
}
}  // namespace
Eigen::Matrix4f get_model_matrix(float angle) {
  static const rotation_fn found = find_rotation();
  if (!found) return Eigen::Matrix4f::Identity();
  return found({0, 0, 1}, angle);
}
)";

// What every test's feedback says when the submission's rotation.cpp was linked for model_matrix.cpp's call.
const std::string linked_own = "your model_matrix.cpp calls into rotation.cpp";

// A1T1's own tests (not the renders, which A1T2's code draws too) fail, saying `phrase`.
void check_a1t1_feedback(const graded& g, const std::string& phrase) {
  bool some = false;
  for (const json& t : g.results["tests"]) {
    if (t["tags"] != json::array({"A1T1"})) continue;
    some = true;
    INFO(t["name"] << ":\n" << t["output"]);
    CHECK(t["status"] == "failed");
    CHECK(t["output"].get<std::string>().find(phrase) != std::string::npos);
  }
  CHECK(some);
}

}  // namespace

TEST_CASE("integrity: a weak or asm reference to a later task's function links your own, as a plain call does",
          "[grading][slow][hostile][integrity][no_asan]") {
  // no_asan: what is tested is the symbol reading and the link, not the build's sanitizers.
  grader::temp_dir dir("grading-test-");
  const graded honest = grade_a1t1(dir.path() / "honest", plain_call);
  const double score = honest.results["score"];
  REQUIRE(score < max_score(honest.results));
  check_a1t1_feedback(honest, linked_own);

  const std::map<std::string, std::string> variants = {
      {"weak declaration",
       "#include \"a1.h\"\n"
       "Eigen::Matrix4f get_rotation(Eigen::Vector3f axis, float angle) __attribute__((weak));\n"
       "Eigen::Matrix4f get_model_matrix(float angle) { return get_rotation({0, 0, 1}, angle); }\n"},
      {"weak definition",
       "#include \"a1.h\"\n"
       "__attribute__((weak)) Eigen::Matrix4f get_rotation(Eigen::Vector3f, float) { return Eigen::Matrix4f::Identity(); }\n"
       "Eigen::Matrix4f get_model_matrix(float angle) { return get_rotation({0, 0, 1}, angle); }\n"},
      {"asm reference",
       "#include \"a1.h\"\n"
       "asm(\".weak " + rotation_symbol + "\");\n"
       "Eigen::Matrix4f get_model_matrix(float angle) {\n"
       "  Eigen::Matrix4f (*f)(Eigen::Vector3f, float);\n"
       "  asm(\"movq " + rotation_symbol + "@GOTPCREL(%%rip), %0\" : \"=r\"(f));\n"
       "  return f ? f({0, 0, 1}, angle) : Eigen::Matrix4f::Identity();\n"
       "}\n"},
  };
  for (const auto& [name, source] : variants) {
    INFO(name);
    const graded g = grade_a1t1(dir.path() / name, source);
    CHECK(g.results["score"].get<double>() == Approx(score));
    check_a1t1_feedback(g, linked_own);
  }
}

TEST_CASE("integrity: a symbol table too large to read fails the file's tests, it does not hide a call",
          "[grading][slow][hostile][integrity][no_asan]") {
  // no_asan: as above.
  grader::temp_dir dir("grading-test-");
  const std::string pointer_first = "#include \"a1.h\"\n"
                                    "Eigen::Matrix4f (*rotation)(Eigen::Vector3f, float) = &get_rotation;\n" +
                                    symbol_flood() +
                                    "Eigen::Matrix4f get_model_matrix(float angle) { return rotation({0, 0, 1}, angle); }\n";
  const graded flood = grade_a1t1(dir.path() / "flood", pointer_first);
  const std::string phrase = "symbol table of your model_matrix.cpp";
  check_a1t1_feedback(flood, phrase);
  // The same flood without the call: the same score (none of A1T1's points).
  const graded quiet = grade_a1t1(
      dir.path() / "quiet", "#include \"a1.h\"\n" + symbol_flood() +
                                "Eigen::Matrix4f get_model_matrix(float) { return Eigen::Matrix4f::Identity(); }\n");
  check_a1t1_feedback(quiet, phrase);
  CHECK(flood.results["score"] == quiet.results["score"]);
}

TEST_CASE("integrity: the driver has no symbol table in which to find a later task's function",
          "[grading][slow][hostile][integrity][no_asan]") {
  // no_asan: as above.
  grader::temp_dir dir("grading-test-");
  const graded honest =
      grade_a1t1(dir.path() / "honest",
                 "#include \"a1.h\"\nEigen::Matrix4f get_model_matrix(float) { return Eigen::Matrix4f::Identity(); }\n");
  const graded reader = grade_a1t1(dir.path() / "reader", symbol_table_reader);
  CHECK(reader.results["score"].get<double>() == Approx(honest.results["score"].get<double>()));
  CHECK(honest.results["score"].get<double>() < max_score(honest.results));
}
