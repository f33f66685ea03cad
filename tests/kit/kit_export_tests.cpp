// grader export-kit: the exported kit holds the public tests and the reference's outputs for them,
// builds nothing from reference/, points nowhere back into the repository, and the scan that proves
// it holds nothing hidden finds each kind of leak once one is planted in a copy. The grader in kit
// mode (the kit's manifest, here written by hand from this build's, so the framework archive is
// reused): selftest fails on the stubs, passes on the reference's files, and refuses a public test
// that has no shipped outputs. The kit's GitHub Actions workflow runs setup.sh and every
// assignment's self-test.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "atomic_file.h"
#include "driver_run.h"
#include "export_kit.h"
#include "grade.h"
#include "kit_scan.h"
#include "manifest.h"
#include "reference_cache.h"
#include "selftest.h"
#include "temp_dir.h"

namespace fs = std::filesystem;

namespace {

const grader::manifest& repository() {
  static const grader::manifest m = grader::load_manifest(GRADER_MANIFEST);
  return m;
}

struct exported {
  grader::temp_dir scratch{"kit-export-test-"};
  grader::kit_export kit;
};

const exported& the_kit() {
  static exported e;
  static const bool done = [] {
    e.kit = grader::export_kit(repository(), e.scratch.path() / "kit", 2, grader::sandbox::instance(), nullptr);
    return true;
  }();
  (void)done;
  return e;
}

void append(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::app);
  out << text;
}

bool names_leak(const std::vector<grader::kit_leak>& leaks, const std::string& file, const std::string& what) {
  for (const grader::kit_leak& leak : leaks) {
    if (leak.file.generic_string() == file && leak.what.find(what) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("function_bodies finds function bodies at namespace and class scope, not initialisers", "[kit]") {
  const std::string source =
      "#include <x>\n// int commented(int a) { return a; }\nnamespace rst {\nnamespace {\n"
      "int f(int a) {\n  if (a) { return 1; }\n  return \"}\"[0];\n}\n}  // namespace\n"
      "const int table[] = {1, 2, 3};\nstruct box { int g() const { return 2; } int n = 0; };\n"
      "auto lambda = [](int b) { return b; };\n}\n";
  const std::vector<std::string> bodies = grader::function_bodies(source);
  REQUIRE(bodies == std::vector<std::string>{"{if(a){return1;}return\"}\"[0];}", "{return2;}"});
  CHECK(grader::normalised_code("a /* b */ +\n c // d\n") == "a+c");
}

TEST_CASE("an exported kit holds the public tests with their outputs and nothing hidden", "[kit]") {
  const exported& e = the_kit();
  const fs::path kit = e.kit.dir;
  INFO("the kit: " << kit.string());
  for (const grader::kit_leak& leak : e.kit.leaks) UNSCOPED_INFO("leak: " << leak.file.string() << ": " << leak.what);
  CHECK(e.kit.leaks.empty());
  CHECK(e.kit.secrets.bodies.size() >= 10);
  CHECK(!e.kit.secrets.hidden_ids.empty());
  for (const char* absent : {"reference", "tests", "grader/samples", "docs/grader.md", "run_tests.sh"})
    CHECK_FALSE(fs::exists(kit / absent));
  for (const char* present : {"CMakeLists.txt", "README.md", "framework/kit.cmake", "grader/cli/main.cpp",
                              "assignments/a2/inside_triangle.cpp", "docs/students.md"})
    CHECK(fs::exists(kit / present));

  // The GitHub Classroom check: setup.sh, then the self-test of every assignment with public tests.
  const std::string workflow = grader::read_file(kit / grader::kit_workflow_path / "selftest.yml");
  std::string matrix = "assignment: [";
  for (const auto& [name, count] : e.kit.public_tests) matrix += (matrix.back() == '[' ? "" : ", ") + name;
  CHECK(e.kit.public_tests.size() >= 4);
  for (const std::string& line : {matrix + "]", std::string("run: ./setup.sh --no-demo"),
                                  std::string("run: build/bin/grader selftest ${{ matrix.assignment }} --out selftest/"),
                                  std::string("path: selftest/${{ matrix.assignment }}/report.html"),
                                  std::string("container: debian:12"), std::string("fail-fast: false")}) {
    INFO(line);
    CHECK(workflow.find(line) != std::string::npos);
  }
  CHECK(workflow.find('\t') == std::string::npos);  // YAML indents with spaces only
  CHECK_FALSE(fs::exists(kit / "grader" / "kit_selftest_workflow.yml"));

  // Every public test is there with the reference's outputs for its input; no hidden one is.
  for (const auto& [name, a] : repository().assignments) {
    for (const grader::test_spec& t : grader::load_assignment_tests(repository(), name, {})) {
      const fs::path file = kit / "grader" / "tests" / name / t.file.filename();
      INFO(t.id);
      if (t.visibility != grader::visibility::visible) {
        CHECK_FALSE(fs::exists(file));
        CHECK_FALSE(fs::exists(kit / "grader" / "expected" / name / t.id));
        continue;
      }
      CHECK(fs::exists(file));
      if (!grader::is_build_test(t)) {
        const fs::path run = kit / "grader" / "expected" / name / t.id / grader::run_key(grader::driver_input(t.input, t.id));
        CHECK(fs::exists(run / "output.json"));
      }
    }
  }

  // Nothing points back into the repository.
  const std::string root = repository().root.string();
  for (const auto& entry : fs::recursive_directory_iterator(kit)) {
    if (!entry.is_regular_file() || entry.file_size() > (1 << 20)) continue;
    INFO(entry.path().string());
    CHECK(grader::read_file(entry.path()).find(root) == std::string::npos);
  }
}

TEST_CASE("the kit scan finds a planted reference body, hidden test id, hidden test file and hidden output", "[kit]") {
  const exported& e = the_kit();
  REQUIRE(e.kit.leaks.empty());
  grader::temp_dir scratch("kit-leak-test-");
  const fs::path kit = scratch.path() / "kit";
  fs::copy(e.kit.dir, kit, fs::copy_options::recursive);
  const grader::manifest& repo = repository();

  // A reference body, re-indented, pasted into the stub of the same task.
  const std::vector<std::string> bodies =
      grader::function_bodies(grader::read_file(repo.root / "reference" / "a2" / "inside_triangle.cpp"));
  REQUIRE(!bodies.empty());
  std::string reformatted;
  for (char c : grader::read_file(repo.root / "reference" / "a2" / "inside_triangle.cpp")) {
    reformatted += c;
    if (c == '\n') reformatted += "\t  ";
  }
  append(kit / "assignments" / "a2" / "inside_triangle.cpp", "\n#if 0\n" + reformatted + "\n#endif\n");

  // A hidden test file, a hidden test's id in a doc, a hidden test's expected output.
  const grader::grading_context context =
      grader::prepare_grading(repo, "a2", {}, 2, grader::sandbox::instance(), nullptr);
  const grader::prepared_test* hidden = nullptr;
  fs::path output;
  for (const grader::prepared_test& t : context.tests) {
    if (t.spec.visibility == grader::visibility::visible || t.build) continue;
    for (const auto& entry : fs::directory_iterator(t.expected)) {
      if (e.kit.secrets.hidden_contents.count(grader::file_content_hash(entry.path()))) {
        hidden = &t;
        output = entry.path();
      }
    }
    if (hidden) break;
  }
  REQUIRE(hidden != nullptr);
  fs::copy_file(hidden->spec.file, kit / "grader" / "tests" / "a2" / hidden->spec.file.filename());
  append(kit / "docs" / "students.md", "\nTry `grader selftest a2 --test " + hidden->spec.id + "`.\n");
  fs::create_directories(kit / "grader" / "expected" / "a2" / "copied");
  fs::copy_file(output, kit / "grader" / "expected" / "a2" / "copied" / "data.bin");

  const std::vector<grader::kit_leak> leaks = grader::scan_kit(kit, e.kit.secrets);
  for (const grader::kit_leak& leak : leaks) UNSCOPED_INFO("leak: " << leak.file.string() << ": " << leak.what);
  const std::string test_file = "grader/tests/a2/" + hidden->spec.file.filename().string();
  CHECK(names_leak(leaks, "assignments/a2/inside_triangle.cpp", "function body of reference/a2/inside_triangle.cpp"));
  CHECK(names_leak(leaks, test_file, "has the name of a hidden test file"));
  CHECK(names_leak(leaks, test_file, "is the hidden test file"));
  CHECK(names_leak(leaks, test_file, "names the hidden test " + hidden->spec.id));
  CHECK(names_leak(leaks, "docs/students.md", "names the hidden test " + hidden->spec.id));
  CHECK(names_leak(leaks, "grader/expected/a2/copied/data.bin", "for the hidden test " + hidden->spec.id));
}

TEST_CASE("in kit mode selftest compares with the shipped outputs: the stubs fail, the reference passes", "[kit]") {
  // Exported to the same place each time, so the kit-mode grader's cache (keyed by the manifest)
  // is reused between runs.
  const fs::path base = KIT_MODE_BUILD_DIR;
  const fs::path kit_dir = base / "kit";
  fs::remove_all(kit_dir);
  fs::remove_all(base / "scratch");
  fs::create_directories(base / "scratch");
  REQUIRE(grader::export_kit(repository(), kit_dir, 2, grader::sandbox::instance(), nullptr).leaks.empty());
  const std::string root = repository().root.string();
  // The manifest the kit's own CMake would write, but with this build's compiled framework.
  nlohmann::json j = nlohmann::json::parse(grader::read_file(GRADER_MANIFEST));
  j["root"] = kit_dir.string();
  j["has_reference"] = false;
  j["build_dir"] = KIT_MODE_BUILD_DIR;
  for (auto& [name, a] : j["assignments"].items()) {
    for (auto& dir : a["include_dirs"]) dir = kit_dir.string() + dir.get<std::string>().substr(root.size());
  }
  const fs::path manifest_file = base / "manifest.json";
  std::ofstream(manifest_file) << j.dump(2);
  const grader::manifest kit = grader::load_manifest(manifest_file);
  REQUIRE_FALSE(kit.has_reference);

  grader::selftest_options options;
  options.assignment = "a0";
  options.selection.tasks = {"A0T1"};
  options.out = base / "scratch" / "selftest";
  std::ostringstream out, log;
  CHECK(grader::run_selftest(kit, options, grader::sandbox::instance(), out, log) == 1);
  INFO(out.str() << log.str());
  CHECK(out.str().find("FAILED a0t1-course") != std::string::npos);

  options.submission = repository().root / "reference" / "a0";
  std::ostringstream out2;
  CHECK(grader::run_selftest(kit, options, grader::sandbox::instance(), out2, log) == 0);
  INFO(out2.str());
  CHECK(out2.str().find("public tests passed.") != std::string::npos);

  // A public test changed after the export has no shipped outputs: the grader says so.
  const fs::path extra = base / "scratch" / "changed-tests";
  fs::create_directories(extra);
  nlohmann::json test = nlohmann::json::parse(grader::read_file(kit_dir / "grader" / "tests" / "a0" / "a0t1-course.json"));
  test["id"] = "a0t1-changed";
  std::ofstream(extra / "a0t1-changed.json") << test.dump(2);
  options.extra_test_dirs = {extra};
  options.selection.test_ids = {"a0t1-changed"};
  try {
    grader::run_selftest(kit, options, grader::sandbox::instance(), out2, log);
    FAIL("a test without shipped outputs was graded");
  } catch (const grader::grader_fault& fault) {
    CHECK(std::string(fault.what()).find("the kit holds no expected outputs") != std::string::npos);
  }
}
