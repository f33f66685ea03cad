// grader export-kit: the exported kit holds the public tests and the reference's outputs for them
// (their float buffers compressed: at most 5 MiB in all), builds nothing from reference/, points
// nowhere back into the repository, and the scan that proves it holds nothing hidden finds each kind
// of leak once one is planted in a copy, raw or compressed. The grader in kit mode (the kit's
// manifest, here written by hand from this build's, so the framework archive is reused): selftest
// fails on the stubs, passes on the reference's files, gives the stubs, the reference and the
// samples the same verdicts with the compressed outputs as with the raw ones, fails a test whose
// shipped file is corrupt naming the file, and refuses a public test that has no shipped outputs.
// The kit's GitHub Actions workflow runs setup.sh and every assignment's self-test. A kit contents
// file (grader/kit/contents.json) with a missing or malformed field is refused, naming the file
// and the field, before anything is written.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/atomic_file.h"
#include "sandbox/driver_run.h"
#include "kit/export_kit.h"
#include "grading/grade.h"
#include "evaluation/data/gzip_file.h"
#include "kit/kit_scan.h"
#include "common/manifest.h"
#include "grading/reference_cache.h"
#include "commands/selftest.h"
#include "common/temp_dir.h"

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

// The manifest the kit's own CMake would write for `kit_dir`, but with this build's compiled
// framework, and `build_dir` (where the kit-mode grader keeps its cache) for its build folder.
grader::manifest kit_mode_manifest(const fs::path& kit_dir, const fs::path& build_dir) {
  const std::string root = repository().root.string();
  nlohmann::json j = nlohmann::json::parse(grader::read_file(GRADER_MANIFEST));
  j["root"] = kit_dir.string();
  j["has_reference"] = false;
  j["build_dir"] = build_dir.string();
  for (auto& [name, a] : j["assignments"].items()) {
    for (auto& dir : a["include_dirs"]) dir = kit_dir.string() + dir.get<std::string>().substr(root.size());
  }
  const fs::path manifest_file = build_dir / "manifest.json";
  std::ofstream(manifest_file) << j.dump(2);
  return grader::load_manifest(manifest_file);
}

// A kit exported afresh into <base>/kit, with the kit-mode manifest, and <base>/scratch emptied.
// The same place each time, so the kit-mode grader's cache (keyed by the manifest) is reused.
grader::manifest fresh_kit(const fs::path& base) {
  fs::remove_all(base / "kit");
  fs::remove_all(base / "scratch");
  fs::create_directories(base / "scratch");
  REQUIRE(grader::export_kit(repository(), base / "kit", 2, grader::sandbox::instance(), nullptr).leaks.empty());
  grader::manifest kit = kit_mode_manifest(base / "kit", base);
  REQUIRE_FALSE(kit.has_reference);
  return kit;
}

// The public tests of `assignment` whose shipped outputs hold a compressed file; with `mistakes`,
// those of them that ship a mistake model's outputs too (more than one run).
std::vector<std::string> compressed_tests(const grader::manifest& kit, const std::string& assignment, bool mistakes) {
  std::vector<std::string> ids;
  for (const grader::test_spec& t : grader::load_assignment_tests(kit, assignment, {})) {
    const fs::path shipped = kit.expected_dir(assignment) / t.id;
    if (!fs::exists(shipped)) continue;
    size_t runs = 0, compressed = 0;
    for (const auto& entry : fs::recursive_directory_iterator(shipped)) {
      runs += entry.is_directory();
      compressed += entry.path().extension() == ".gz";
    }
    if (compressed > 0 && (!mistakes || runs > 1)) ids.push_back(t.id);
  }
  return ids;
}

// A self-test's exit status and its verdict on each test: name -> status, score and tags (the
// tasks and the recognised mistake), from its results.json.
struct verdicts {
  int status = -1;
  std::map<std::string, std::string> tests;
};

verdicts selftest_verdicts(const grader::manifest& kit, const std::string& assignment,
                           const std::vector<std::string>& test_ids, const fs::path& submission, const fs::path& out) {
  grader::selftest_options options;
  options.assignment = assignment;
  options.selection.test_ids = test_ids;
  options.submission = submission;
  options.out = out;
  std::ostringstream printed, log;
  verdicts v;
  v.status = grader::run_selftest(kit, options, grader::sandbox::instance(), printed, log);
  const nlohmann::json results = nlohmann::json::parse(grader::read_file(out / "results.json"));
  for (const nlohmann::json& t : results.at("tests")) {
    v.tests[t.at("name")] = t.at("status").get<std::string>() + " " + t.at("score").dump() + " " + t.at("tags").dump();
  }
  return v;
}

// Copies the task files of `assignment` from `from` into the kit's assignments/<assignment>/.
void put_task_files(const grader::manifest& kit, const std::string& assignment, const fs::path& from) {
  for (const grader::task_file& task : kit.assignment(assignment).tasks)
    fs::copy_file(from / task.file, kit.root / "assignments" / assignment / task.file,
                  fs::copy_options::overwrite_existing);
}

// The kit's expected outputs of `assignment` replaced by the reference's raw ones, as the kit
// shipped them before they were compressed; each compressed file checked to inflate to them.
// Returns how many files were compressed.
size_t ship_raw_outputs(const fs::path& kit_dir, const std::string& assignment) {
  const grader::grading_context context =
      grader::prepare_grading(repository(), assignment, {}, 2, grader::sandbox::instance(), nullptr);
  size_t compressed = 0;
  for (const grader::prepared_test& t : context.tests) {
    if (t.spec.visibility != grader::visibility::visible || t.build) continue;
    std::vector<std::pair<fs::path, nlohmann::json>> runs = {{t.expected, t.spec.input}};
    for (size_t m = 0; m < t.mistakes.size(); ++m) {
      if (!t.mistake_outs[m].empty()) runs.emplace_back(t.mistake_outs[m], t.mistakes[m].input);
    }
    for (const auto& [from, input] : runs) {
      const fs::path shipped = kit_dir / "grader" / "expected" / assignment / t.spec.id /
                               grader::run_key(grader::driver_input(input, t.spec.id));
      for (const auto& entry : fs::directory_iterator(from)) {
        const fs::path raw = shipped / entry.path().filename(), packed = grader::gzip_name(raw);
        INFO(packed.string());
        if (fs::exists(packed)) {
          const grader::gzip_content inflated = grader::read_gzip_file(packed, fs::file_size(entry.path()));
          REQUIRE(inflated.bytes);
          CHECK(*inflated.bytes == grader::read_file(entry.path()));
          fs::remove(packed);
          ++compressed;
        }
        fs::copy_file(entry.path(), raw, fs::copy_options::overwrite_existing);
      }
    }
  }
  return compressed;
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

TEST_CASE("export-kit refuses a contents file with a missing or malformed field, naming it, before writing", "[kit]") {
  const nlohmann::json contents =
      nlohmann::json::parse(grader::read_file(repository().root / "grader" / "kit" / "contents.json"));
  nlohmann::json without_trees = contents, malformed = contents;
  without_trees.erase("kit_trees");
  malformed["left_out"]["paths"] = "grader/tests";
  for (const auto& [field, broken] : {std::pair{std::string("\"kit_trees\""), without_trees},
                                      std::pair{std::string("\"left_out.paths\""), malformed}}) {
    INFO(field);
    grader::temp_dir scratch("kit-contents-test-");
    grader::manifest repo = repository();
    repo.root = scratch.path() / "repo";
    const fs::path file = repo.root / "grader" / "kit" / "contents.json";
    fs::create_directories(file.parent_path());
    std::ofstream(file) << broken.dump(2);
    const fs::path dir = scratch.path() / "kit";
    std::string message;
    try {
      grader::export_kit(repo, dir, 1, grader::sandbox::instance(), nullptr);
    } catch (const std::exception& e) {
      message = e.what();
    }
    CHECK(message.find(file.string()) != std::string::npos);
    CHECK(message.find(field) != std::string::npos);
    CHECK_FALSE(fs::exists(dir));
  }
}

TEST_CASE("an exported kit holds the public tests with their outputs and nothing hidden", "[kit]") {
  const exported& e = the_kit();
  const fs::path kit = e.kit.dir;
  INFO("the kit: " << kit.string());
  for (const grader::kit_leak& leak : e.kit.leaks) UNSCOPED_INFO("leak: " << leak.file.string() << ": " << leak.what);
  CHECK(e.kit.leaks.empty());
  CHECK(e.kit.secrets.bodies.size() >= 10);

  // Small enough to hand out: the expected outputs' float buffers are compressed, none is raw.
  std::cout << "the exported kit: " << e.kit.files << " files, " << e.kit.bytes << " bytes ("
            << double(e.kit.bytes) / (1 << 20) << " MiB)\n";
  CHECK(e.kit.bytes <= 5u << 20);
  size_t compressed = 0;
  for (const auto& entry : fs::recursive_directory_iterator(kit / "grader" / "expected")) {
    INFO(entry.path().string());
    CHECK(entry.path().extension() != ".f32");
    compressed += entry.path().extension() == ".gz";
  }
  CHECK(compressed > 0);
  CHECK(!e.kit.secrets.hidden_ids.empty());
  for (const char* absent : {"reference", "tests", "grader/samples", "docs/instructors", "run_tests.sh"})
    CHECK_FALSE(fs::exists(kit / absent));
  for (const char* present : {"CMakeLists.txt", "README.md", "framework/kit.cmake", "grader/cli/main.cpp",
                              "assignments/a2/inside_triangle.cpp", "docs/students/README.md"})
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
  append(kit / "docs" / "students" / "README.md", "\nTry `grader selftest a2 --test " + hidden->spec.id + "`.\n");
  // ... raw, compressed as the kit ships outputs, compressed under any name, and a gzip file the scan
  // cannot look into.
  const fs::path copied = kit / "grader" / "expected" / "a2" / "copied";
  fs::create_directories(copied);
  fs::copy_file(output, copied / "data.bin");
  grader::write_gzip_copy(output, copied / "color.f32.gz");
  grader::write_gzip_copy(output, copied / "other.bin");
  std::string corrupt = grader::read_file(copied / "color.f32.gz");
  corrupt.resize(corrupt.size() / 2);
  std::ofstream(copied / "truncated.gz", std::ios::binary) << corrupt;

  const std::vector<grader::kit_leak> leaks = grader::scan_kit(kit, e.kit.secrets);
  for (const grader::kit_leak& leak : leaks) UNSCOPED_INFO("leak: " << leak.file.string() << ": " << leak.what);
  const std::string test_file = "grader/tests/a2/" + hidden->spec.file.filename().string();
  CHECK(names_leak(leaks, "assignments/a2/inside_triangle.cpp", "function body of reference/a2/inside_triangle.cpp"));
  CHECK(names_leak(leaks, test_file, "has the name of a hidden test file"));
  CHECK(names_leak(leaks, test_file, "is the hidden test file"));
  CHECK(names_leak(leaks, test_file, "names the hidden test " + hidden->spec.id));
  CHECK(names_leak(leaks, "docs/students/README.md", "names the hidden test " + hidden->spec.id));
  CHECK(names_leak(leaks, "grader/expected/a2/copied/data.bin", "for the hidden test " + hidden->spec.id));
  for (const char* compressed : {"color.f32.gz", "other.bin"}) {
    CHECK(names_leak(leaks, std::string("grader/expected/a2/copied/") + compressed,
                     "for the hidden test " + hidden->spec.id + ", compressed"));
  }
  CHECK(names_leak(leaks, "grader/expected/a2/copied/truncated.gz",
                   "cannot be inflated, so the scan cannot look into it"));
}

TEST_CASE("in kit mode selftest uses the shipped outputs: the stubs fail, the reference passes, a corrupt one is named",
          "[kit][slow]") {
  const fs::path base = KIT_MODE_BUILD_DIR;
  const grader::manifest kit = fresh_kit(base);
  const fs::path kit_dir = kit.root;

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

  // A corrupt shipped file fails its test with a message naming the file.
  bool corrupted = false;
  for (const auto& [name, a] : kit.assignments) {
    for (const grader::test_spec& t : grader::load_assignment_tests(kit, name, {})) {
      if (corrupted || grader::is_build_test(t)) continue;
      const fs::path packed =
          kit.expected_dir(name) / t.id / grader::run_key(grader::driver_input(t.input, t.id)) / "color.f32.gz";
      if (!fs::exists(packed)) continue;
      const std::string intact = grader::read_file(packed);
      std::ofstream(packed, std::ios::binary | std::ios::trunc) << intact.substr(0, intact.size() / 2);
      grader::selftest_options one;
      one.assignment = name;
      one.selection.test_ids = {t.id};
      one.out = base / "scratch" / "corrupt";
      std::ostringstream printed;
      CHECK(grader::run_selftest(kit, one, grader::sandbox::instance(), printed, log) == 1);
      INFO(printed.str());
      CHECK(printed.str().find("The grader could not use the reference's outputs for this test (the output file " +
                               packed.string() + " is truncated") != std::string::npos);
      corrupted = true;
    }
  }
  CHECK(corrupted);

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

namespace {

// The first two samples of an assignment by name: what the compressed outputs are compared on
// (every sample's own mistake is the samples test's, tests/grader/cli/grading_tests.cpp; grading
// them all here twice would cost minutes for no other check).
std::vector<fs::path> some_samples(const std::string& assignment) {
  std::vector<fs::path> all;
  for (const auto& sample : fs::directory_iterator(repository().root / "grader" / "samples" / assignment))
    all.push_back(sample.path());
  std::sort(all.begin(), all.end());
  if (all.size() > 2) all.resize(2);
  return all;
}

}  // namespace

TEST_CASE("in kit mode the compressed outputs give the raw ones' verdicts on the reference and the samples",
          "[kit][slow]") {
  // A kit and a kit-mode cache of its own, apart from the test above's (they may run at once).
  const fs::path base = fs::path(KIT_MODE_BUILD_DIR) / "verdicts";
  fs::create_directories(base);
  const grader::manifest kit = fresh_kit(base);

  // The public tests with compressed outputs on the stubs and on the reference (its files copied
  // into the kit, as the self-test links the kit's own upstream files), and those that ship a
  // mistake model's outputs on the samples, with the compressed outputs and then with the
  // reference's raw ones in their place: the same exit status, and per test the same status, score
  // and recognised mistake.
  std::map<std::string, std::vector<std::string>> compressed, with_mistakes;
  for (const auto& [name, a] : kit.assignments) {
    std::vector<std::string> ids = compressed_tests(kit, name, false);
    if (!ids.empty()) compressed[name] = ids;
    with_mistakes[name] = compressed_tests(kit, name, true);
  }
  REQUIRE(!compressed.empty());
  const auto run_all = [&](const std::string& outputs) {
    std::map<std::string, verdicts> all;
    const fs::path scratch = base / "scratch" / outputs;
    const auto put_all = [&](const std::string& tree) {
      for (const auto& [name, info] : kit.assignments) put_task_files(kit, name, repository().root / tree / name);
    };
    // (The stubs fail every test either way: the test above checks that they fail on the
    // compressed outputs, and their verdicts here would cost as many self-tests again.)
    put_all("reference");
    for (const auto& [a, ids] : compressed) {
      all["reference " + a] = selftest_verdicts(kit, a, ids, {}, scratch / ("reference-" + a));
      if (with_mistakes[a].empty()) continue;
      for (const fs::path& sample : some_samples(a)) {
        const std::string name = sample.filename().string();
        all["sample " + a + " " + name] = selftest_verdicts(kit, a, with_mistakes[a], sample, scratch / (a + "-" + name));
      }
    }
    put_all("assignments");
    return all;
  };
  const std::map<std::string, verdicts> with_gzip = run_all("gzip");
  size_t files = 0;
  for (const auto& [a, ids] : compressed) files += ship_raw_outputs(kit.root, a);
  CHECK(files > 0);
  const std::map<std::string, verdicts> with_raw = run_all("raw");
  size_t mistakes_named = 0;
  for (const auto& [run, v] : with_gzip) {
    INFO(run);
    for (const auto& [test, verdict] : v.tests) mistakes_named += verdict.find("mistake:") != std::string::npos;
    if (run.rfind("sample", 0) != 0) CHECK(v.status == 0);
    CHECK(!v.tests.empty());
    CHECK(v.status == with_raw.at(run).status);
    CHECK(v.tests == with_raw.at(run).tests);
  }
  CHECK(mistakes_named > 0);
}
