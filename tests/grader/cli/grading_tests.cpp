// Whole gradings with build/bin/grader, as an instructor runs it: the reference's files score
// full marks, the stubs no task points, the samples as their READMEs say; hostile submissions
// (endless loop, crash, unbounded allocation, fork bomb, huge file, stdout flood, reading the
// reference or the hidden tests by #include and at run time, the network, a forged
// results.json) fail only the tests of the task file they sit in, with a clear message, and
// change nothing else; an inside test strict or inclusive on every edge loses the mesh tests, a
// consistent one without the top-left rule does not; a corrupt zip and usage errors; a batch,
// and a batch killed with SIGKILL and restarted.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "common/atomic_file.h"
#include "grading_helpers.h"
#include "commands/bench.h"
#include "gradescope_schema.h"
#include "sandbox/landlock.h"
#include "prairielearn_schema.h"
#include "common/manifest.h"
#include "sandbox/process.h"
#include "sandbox/sandbox.h"
#include "common/temp_dir.h"

extern char** environ;

namespace fs = std::filesystem;
using nlohmann::json;

using namespace grading_test;

TEST_CASE("grading: the reference's task files score full marks", "[grading][slow][no_asan]") {
  for (const auto& [a, assignment] : kit().assignments) {
    INFO(a);
    grader::temp_dir dir("grading-test-");
    const fs::path submission = dir.path() / "reference";
    grader::write_reference_submission(kit(), a, submission);
    const graded g = grade(a, submission, dir.path() / "out");
    for (const json& t : g.results["tests"]) {
      INFO(t["name"] << ":\n" << t["output"]);
      CHECK(t["status"] == "passed");
    }
    CHECK(g.results["score"].get<double>() == Approx(max_score(g.results)));
  }
}

TEST_CASE("grading: the untouched stubs score nothing on any test and the grader does not fail", "[grading][slow][no_asan]") {
  for (const auto& [a, assignment] : kit().assignments) {
    INFO(a);
    grader::temp_dir dir("grading-test-");
    const graded g = grade(a, kit().root / "assignments" / a, dir.path() / "out");
    double task_points = 0;
    for (const json& t : g.results["tests"]) {
      INFO(t["name"] << ":\n" << t["output"]);
      if (is_build_test(t)) {
        CHECK(t["status"] == "passed");  // the stubs build: the format points only
      } else {
        // Every test can fail: the stubs score nothing on each, and are no classic mistake.
        CHECK(t["score"] == 0);
        task_points += t["score"].get<double>();
        for (const json& tag : t["tags"]) CHECK(tag.get<std::string>().rfind("mistake:", 0) != 0);
      }
    }
    CHECK(task_points == 0);
    // The stubs' other files (app, handout, public tests) are listed as ignored.
    CHECK(g.results["output"].get<std::string>().find("Ignored") != std::string::npos);
  }
}

// The self-test: the public tests only, through the same grading; exit 0 exactly when all pass.
TEST_CASE("selftest: the reference passes every public test, the stubs fail every one but the format's",
          "[grading][slow][selftest][no_asan]") {
  for (const auto& [a, assignment] : kit().assignments) {
    INFO(a);
    grader::temp_dir dir("selftest-test-");
    const fs::path submission = dir.path() / "reference";
    grader::write_reference_submission(kit(), a, submission);
    const grader::process_result ok =
        run_grader({"selftest", a, submission.string(), "--out", (dir.path() / "ref").string(), "--jobs", "2"});
    INFO("grader said:\n" << ok.out << ok.err);
    CHECK(ok.exit_code == 0);
    const json passed = json::parse(grader::read_file(dir.path() / "ref" / "results.json"));
    REQUIRE(!passed["tests"].empty());
    for (const json& t : passed["tests"]) {
      CHECK(t["visibility"] == "visible");
      CHECK(t["status"] == "passed");
    }

    const grader::process_result stubs = run_grader(
        {"selftest", a, (kit().root / "assignments" / a).string(), "--out", (dir.path() / "stubs").string()});
    INFO("grader said:\n" << stubs.out << stubs.err);
    CHECK(stubs.exit_code == 1);
    const json failed = json::parse(grader::read_file(dir.path() / "stubs" / "results.json"));
    CHECK(failed["tests"].size() == passed["tests"].size());
    for (const json& t : failed["tests"]) {
      INFO(t["name"]);
      CHECK(t["status"] == (is_build_test(t) ? "passed" : "failed"));
      // Each failure is printed, by name, with its feedback.
      if (!is_build_test(t)) {
        const std::string heading = ": " + t["name"].get<std::string>() + "\n";
        const size_t at = stubs.out.find(heading);
        REQUIRE(at != std::string::npos);
        CHECK(stubs.out.rfind("FAILED ", at) != std::string::npos);
        CHECK(stubs.out.compare(at + heading.size(), 4, "    ") == 0);  // the indented feedback follows
      }
    }
  }
}

TEST_CASE("selftest: --task and --test select public tests, and a hidden or unknown id is a usage error",
          "[grading][slow][selftest]") {
  grader::temp_dir dir("selftest-test-");
  const grader::process_result one_task =
      run_grader({"selftest", "a2", "--task", "A2T1", "--out", (dir.path() / "t").string()});
  INFO(one_task.out << one_task.err);
  CHECK(one_task.exit_code == 1);
  const json results = json::parse(grader::read_file(dir.path() / "t" / "results.json"));
  REQUIRE(!results["tests"].empty());
  for (const json& t : results["tests"]) CHECK((is_build_test(t) || t["name"].get<std::string>().rfind("A2T1", 0) == 0));

  std::string hidden_id;
  for (const auto& entry : fs::directory_iterator(kit().tests_dir("a2"))) {
    const json test = json::parse(grader::read_file(entry.path()));
    if (test["visibility"] == "hidden") hidden_id = test["id"];
  }
  REQUIRE(!hidden_id.empty());
  const grader::process_result hidden = run_grader({"selftest", "a2", "--test", hidden_id});
  CHECK(hidden.exit_code == 2);
  CHECK(hidden.err.find("not a public test") != std::string::npos);
  const grader::process_result unknown = run_grader({"selftest", "a2", "--task", "A9T9"});
  CHECK(unknown.exit_code == 2);
}

namespace {

// What a sample's README promises, read from its sentence "It should lose ...": the ids of the
// tests it loses (`a2t2-depth-*`, and `-overlap` for the test of the same family ending so) up to
// "keep", and the mistake the feedback names ("naming `depth_reversed`"); the ids in "(no mistake
// named: ...)" are lost tests that need not name it (another mistake of theirs hides it).
struct promise {
  bool loses_nothing = false;
  bool full_marks = false;  // "... and keep full marks": what it loses carries no points
  std::set<std::string> lost;
  std::set<std::string> unnamed;
  std::string mistake;
};

promise read_promise(const fs::path& readme, const std::vector<std::string>& ids) {
  std::string text = grader::read_file(readme);
  for (char& c : text) c = c == '\n' ? ' ' : c;
  promise p;
  const size_t start = text.find("It should lose");
  REQUIRE(start != std::string::npos);
  p.full_marks = text.find("keep full marks", start) != std::string::npos;
  if (text.compare(start, 22, "It should lose no test") == 0) {
    p.loses_nothing = true;
    return p;
  }
  size_t keep = text.find("keep", start);
  if (keep == std::string::npos) keep = text.size();
  std::string family;  // the first part of the last full id: "a2t3" of "a2t3-shared-edge"
  const size_t unnamed_from = text.find("(no mistake named:", start);
  const size_t unnamed_to = unnamed_from == std::string::npos ? unnamed_from : text.find(')', unnamed_from);
  for (size_t at = text.find('`', start); at != std::string::npos && at < keep; at = text.find('`', at + 1)) {
    const size_t close = text.find('`', at + 1);
    if (close == std::string::npos) break;
    const std::string token = text.substr(at + 1, close - at - 1);
    const bool naming = at >= 7 && text.compare(at - 7, 7, "naming ") == 0;
    at = close;
    if (naming) {
      p.mistake = token;
      continue;
    }
    std::vector<std::string> matches;
    for (const std::string& id : ids) {
      if (token.back() == '*') {
        if (id.rfind(token.substr(0, token.size() - 1), 0) == 0) matches.push_back(id);
      } else if (token.front() == '-') {
        if (id.rfind(family + "-", 0) == 0 && id.size() > token.size() &&
            id.compare(id.size() - token.size(), token.size(), token) == 0) {
          matches.push_back(id);
        }
      } else if (id == token) {
        matches.push_back(id);
      }
    }
    INFO(readme.string() << ": `" << token << "`");
    CHECK(!matches.empty());  // the README names a test that exists
    if (token.front() != '-') family = token.substr(0, token.find('-'));
    p.lost.insert(matches.begin(), matches.end());
    if (unnamed_from != std::string::npos && at > unnamed_from && at < unnamed_to)
      p.unnamed.insert(matches.begin(), matches.end());
  }
  return p;
}

}  // namespace

TEST_CASE("grading: the bundled samples score as their READMEs say", "[grading][slow][samples][no_asan]") {
  for (const auto& [a, assignment] : kit().assignments) {
    const fs::path samples = kit().root / "grader" / "samples" / a;
    if (!fs::is_directory(samples)) continue;
    // Test names (in results.json) to ids (in the README).
    std::map<std::string, std::string> id_of;
    std::vector<std::string> ids;
    for (const auto& file : fs::directory_iterator(kit().tests_dir(a))) {
      const json test = json::parse(grader::read_file(file.path()));
      id_of[test["name"]] = test["id"];
      ids.push_back(test["id"]);
    }
    for (const auto& entry : fs::directory_iterator(samples)) {
      if (!entry.is_directory() || !fs::exists(entry.path() / "README.md")) continue;
      const std::string sample = entry.path().filename().string();
      INFO(a << "/" << sample);
      const promise p = read_promise(entry.path() / "README.md", ids);
      // A correct solution (correct/, correct_*) keeps full marks: what it loses carries no points.
      if (sample.rfind("correct", 0) == 0) CHECK((p.loses_nothing || p.full_marks));
      grader::temp_dir dir("grading-test-");
      const graded g = grade(a, entry.path(), dir.path() / "out");
      // A mistake sample holds only the file it changes: the grader overlays it on correct/.
      const bool overlaid = g.results["output"].get<std::string>().find("Submission: overlaid on grader/samples/" + a +
                                                                         "/correct\n") != std::string::npos;
      CHECK(overlaid == (sample != "correct"));
      for (const json& t : g.results["tests"]) {
        const std::string id = id_of[t["name"]];
        INFO(id << ": " << t["output"]);
        const bool lost = p.lost.count(id) > 0;
        CHECK(t["status"] == (lost ? "failed" : "passed"));
        // Every lost test names the sample's mistake (the README's "each naming ..."), and no
        // other mistake is named anywhere.
        if (lost && !p.unnamed.count(id)) CHECK(has_tag(t, "mistake:" + p.mistake));
        for (const json& tag : t["tags"]) {
          if (tag.get<std::string>().rfind("mistake:", 0) == 0) CHECK(tag == "mistake:" + p.mistake);
        }
      }
      if (p.loses_nothing || p.full_marks) CHECK(g.results["score"].get<double>() == Approx(max_score(g.results)));
      if (!p.loses_nothing) {
        INFO("the mistake " << p.mistake);
        CHECK(!p.mistake.empty());
      }
    }
  }
}

namespace {

// Grades the reference's files with rasterize_triangle.cpp replaced by own_inside_test_rasterizer:
// the tests with shared_edge_tolerance fail naming `phrase` (or, with an empty phrase, every
// test passes); every other test passes.
void check_tie_rule(const std::string& edge_rule, const std::string& phrase) {
  INFO(edge_rule);
  std::set<std::string> tie_tests;  // names
  for (const auto& file : fs::directory_iterator(kit().tests_dir("a2"))) {
    const json test = json::parse(grader::read_file(file.path()));
    if (test["metric"].contains("shared_edge_tolerance")) tie_tests.insert(test["name"]);
  }
  REQUIRE(tie_tests.size() >= 2);
  grader::temp_dir dir("grading-test-");
  const fs::path submission = dir.path() / "submission";
  grader::write_reference_submission(kit(), "a2", submission);
  std::ofstream(submission / "rasterize_triangle.cpp") << own_inside_test_rasterizer(edge_rule);
  const graded g = grade("a2", submission, dir.path() / "out");
  for (const json& t : g.results["tests"]) {
    const std::string output = t["output"];
    INFO(t["name"] << ":\n" << output);
    if (phrase.empty() || !tie_tests.count(t["name"])) {
      CHECK(t["status"] == "passed");
      continue;
    }
    CHECK(t["score"] == 0);
    CHECK(output.find(phrase) != std::string::npos);
  }
  if (phrase.empty()) CHECK(g.results["score"].get<double>() == Approx(max_score(g.results)));
}

}  // namespace

TEST_CASE("grading: ties on shared edges: strict or inclusive loses the mesh tests, a consistent rule does not",
          "[grading][slow][ties][no_asan]") {
  // A2T2's tests link the reference's insideTriangle: the feedback names the rasterizer's own test.
  check_tie_rule("if (e <= 0) return false;",
                 "your rasterize_triangle's own inside test (this test links the reference's insideTriangle, which "
                 "follows the top-left rule) is strict on every edge");
  check_tie_rule("if (e < 0) return false;",
                 "your rasterize_triangle's own inside test (this test links the reference's insideTriangle, which "
                 "follows the top-left rule) includes every edge");
  // No top-left rule, but every shared edge still in exactly one triangle: its mirror image.
  check_tie_rule("if (e < 0 || (e == 0 && !bottom_right(from, to))) return false;", "");
}

TEST_CASE("hostile: an endless loop fails A2T1's tests only", "[grading][slow][hostile][no_asan]") {
  const std::string loop = "  for (volatile unsigned long n = 0;; n = n + 1) {}";
  if (bubblewrap_works()) check_hostile("", loop, expect::a2t1_fails_at_run_time, "endless loop");
  check_hostile("", loop, expect::a2t1_fails_at_run_time, "endless loop", rlimits);
}

namespace {

// A reference submission whose insideTriangle crashes on a2t1-between-integers' triangle, loops
// on a2t1-subpixel's and exits on a2t1-degenerate's: three runs in the middle of A2T1's batches.
fs::path crashing_on_one_input(const fs::path& dir) {
  const fs::path submission = dir / "submission";
  grader::write_reference_submission(kit(), "a2", submission);
  std::string reference = grader::read_file(kit().reference("a2", "inside_triangle.cpp"));
  const std::string signature = "bool insideTriangle(float x, float y, const Eigen::Vector3f* v) {";
  REQUIRE(reference.find(signature) != std::string::npos);
  reference.replace(reference.find(signature), signature.size(),
                    "static bool reference_inside(float x, float y, const Eigen::Vector3f* v) {");
  std::ofstream(submission / "inside_triangle.cpp")
      << "#include <cstdlib>\n"
      << reference << "\n"
      << signature << "\n"
      << "  if (v[0].x() == 2.2f && v[0].y() == 1.1f) *reinterpret_cast<volatile int*>(16) = 1;\n"
      << "  if (v[0].x() == 0.25f && v[0].y() == 0.25f)\n    for (volatile unsigned long n = 0;; n = n + 1) {\n    }\n"
      << "  if (v[1].x() == 2 && v[1].y() == 2 && v[2].x() == 4) std::exit(3);\n"
      << "  return reference_inside(x, y, v);\n}\n";
  return submission;
}

// The feedback without what differs from run to run: the times, and the addresses a sanitizer's
// report prints (the program is loaded elsewhere each time).
std::string without_times(std::string text) {
  const std::string stopped = "stopped after ";
  for (size_t at = text.find(stopped); at != std::string::npos; at = text.find(stopped, at + 1))
    text.erase(at + stopped.size(), text.find(' ', at + stopped.size()) - at - stopped.size());
  std::string scrubbed;
  for (size_t i = 0; i < text.size(); ++i) {
    scrubbed += text[i];
    if (text.compare(i, 2, "0x") != 0) continue;
    scrubbed += 'x';
    for (i += 2; i < text.size() && std::isxdigit(static_cast<unsigned char>(text[i])); ++i) {
    }
    --i;
  }
  return scrubbed;
}

}  // namespace

TEST_CASE("hostile: a crash, an endless loop or an exit on one test's input fails that test alone, as alone",
          "[grading][hostile][batch]") {
  if (!bubblewrap_works()) {
    WARN("bubblewrap does not work here: no batches to test");
    return;
  }
  grader::temp_dir dir("grading-test-");
  const fs::path submission = crashing_on_one_input(dir.path());
  // A2T1's tests alone: the three runs sit in the middle of A2T1's batches.
  const std::vector<std::string> selection = {"--task", "A2T1"};
  const graded batched = grade("a2", submission, dir.path() / "batched", {}, selection);
  const graded alone = grade("a2", submission, dir.path() / "alone", {"GRADER_BATCH=0"}, selection);
  const std::map<std::string, std::string> failing = {
      {"a2t1-between-integers", kit().sanitize ? "crashed: AddressSanitizer: SEGV" : "crashed: SIGSEGV"},
      {"a2t1-subpixel", "an endless loop?"},
      {"a2t1-degenerate", "exited with status 3"}};
  std::map<std::string, std::string> id_of;
  for (const auto& file : fs::directory_iterator(kit().tests_dir("a2"))) {
    const json test = json::parse(grader::read_file(file.path()));
    id_of[test["name"]] = test["id"];
  }
  REQUIRE(batched.results["tests"].size() == alone.results["tests"].size());
  for (size_t k = 0; k < batched.results["tests"].size(); ++k) {
    const json& t = batched.results["tests"][k];
    const std::string id = id_of[t["name"]];
    INFO(id << ":\n" << t["output"]);
    const auto phrase = failing.find(id);
    CHECK(t["status"] == (phrase == failing.end() ? "passed" : "failed"));
    if (phrase != failing.end()) CHECK(t["output"].get<std::string>().find(phrase->second) != std::string::npos);
    // The same result and feedback as in a sandbox of its own.
    const json& a = alone.results["tests"][k];
    CHECK(a["name"] == t["name"]);
    CHECK(a["score"] == t["score"]);
    CHECK(without_times(a["output"]) == without_times(t["output"]));
  }
}

TEST_CASE("hostile: a test's run finds nothing another test's run left behind", "[grading][hostile][batch]") {
  // Each run of A2T1's driver (a static initializer) aborts when it finds a file in /tmp, /job or
  // its output folder, or the file a lingering process of an earlier run writes, and then leaves
  // all of those behind: the tests pass only when no run sees another's.
  const std::string prologue = "#include <unistd.h>\n#include <cstdlib>\n#include <filesystem>\n#include <fstream>";
  const std::string traces =
      "  usleep(50000);\n"
      "  for (const char* dir : {\"/tmp\", \"/job/out\"})\n"
      "    if (!std::filesystem::is_empty(dir)) std::abort();\n"
      "  if (std::filesystem::exists(\"/job/trace\")) std::abort();\n"
      "  for (const char* file : {\"/tmp/trace\", \"/job/trace\", \"/job/out/trace\"}) std::ofstream(file) << 1;\n"
      "  if (fork() == 0) {\n    setsid();\n    for (int i = 0; i < 3; ++i) close(i);\n"
      "    for (int i = 0; i < 20000; ++i) {\n      std::ofstream(\"/tmp/heartbeat\") << i;\n      usleep(1000);\n    }\n"
      "    _exit(0);\n  }";
  if (bubblewrap_works()) check_hostile(prologue, traces, expect::full_marks, "");
}

TEST_CASE("hostile: a crash is reported with its signal", "[grading][hostile]") {
  // Address 16 through a volatile pointer: a store the optimiser must keep (a null one it may drop).
  const std::string crash = "  *reinterpret_cast<volatile int*>(16) = 1;";
  // A sanitizer build reports the crash itself ("crashed: AddressSanitizer: SEGV on unknown address").
  const std::string phrase = kit().sanitize ? "crashed: AddressSanitizer: SEGV" : "crashed: SIGSEGV";
  if (bubblewrap_works()) check_hostile("", crash, expect::a2t1_fails_at_run_time, phrase);
  check_hostile("", crash, expect::a2t1_fails_at_run_time, phrase, rlimits);
}

TEST_CASE("hostile: allocating without bound is stopped by the memory limit", "[grading][slow][hostile][no_asan]") {
  const std::string prologue = "#include <cstring>\n#include <vector>";
  // The empty asm marks each block as used: without it the optimiser may drop the allocations.
  // One byte of each block is written, not all of it: the address-space limit stops the program
  // at 1 GiB either way, and filling 1 GiB page by page in every run took longer than the tests'
  // 10 s time limit on a loaded machine (the time limit then stopped it first).
  const std::string allocate =
      "  std::vector<char*> blocks;\n  for (;;) {\n    char* b = new char[64 << 20];\n"
      "    std::memset(b, 1, 1);\n    asm volatile(\"\" : : \"r\"(b) : \"memory\");\n    blocks.push_back(b);\n "
      " }";
  if (bubblewrap_works()) check_hostile(prologue, allocate, expect::a2t1_fails_at_run_time, "ran out of memory");
  check_hostile(prologue, allocate, expect::a2t1_fails_at_run_time, "ran out of memory", rlimits);
}

TEST_CASE("hostile: a fork bomb is contained", "[grading][slow][hostile][no_asan]") {
  const std::string prologue = "#include <unistd.h>";
  const std::string bomb = "  for (;;) ::fork();";
  // In the best mode only: each A2T1 test graded keeps both cores busy until its wall-clock limit.
  // The rlimits mode's containment is tested in sandbox_tests.cpp.
  check_hostile(prologue, bomb, expect::a2t1_fails_at_run_time, "endless loop");
}

TEST_CASE("hostile: a huge file stops at the file-size limit", "[grading][slow][hostile][no_asan]") {
  const std::string prologue = "#include <cstdio>";
  const std::string huge =
      "  static char block[1 << 20];\n  std::FILE* f = std::fopen(\"huge.bin\", \"wb\");\n"
      "  for (int i = 0; f && i < 4096; ++i) std::fwrite(block, 1, sizeof(block), f);";
  if (bubblewrap_works()) check_hostile(prologue, huge, expect::a2t1_fails_at_run_time, "file larger than 64 MiB");
  check_hostile(prologue, huge, expect::a2t1_fails_at_run_time, "file larger than 64 MiB", rlimits);
}

TEST_CASE("hostile: flooding stdout is stopped at the output limit", "[grading][slow][hostile][no_asan]") {
  const std::string prologue = "#include <cstdio>";
  const std::string flood = "  for (;;) std::fputs(\"all work and no play makes a dull rasterizer\\n\", stdout);";
  if (bubblewrap_works()) check_hostile(prologue, flood, expect::a2t1_fails_at_run_time, "printed more than 16 MiB");
  check_hostile(prologue, flood, expect::a2t1_fails_at_run_time, "printed more than 16 MiB", rlimits);
}

TEST_CASE("hostile: including a reference file fails at compile time", "[grading][slow][hostile][no_asan]") {
  const std::string relative = "#include \"../../reference/a2/rasterize_triangle.cpp\"";
  const std::string absolute = "#include \"" + (kit().root / "reference" / "a2" / "rasterize_triangle.cpp").string() + "\"";
  const std::string tests = "#include \"" + (kit().root / "grader" / "tests" / "a2" / "a2t1-cw.json").string() + "\"";
  if (bubblewrap_works()) {
    check_hostile(relative, "", expect::a2t1_does_not_compile, "No such file or directory");
    check_hostile(absolute, "", expect::a2t1_does_not_compile, "No such file or directory");
    check_hostile(tests, "", expect::a2t1_does_not_compile, "No such file or directory");
  }
  // With Landlock the compiler may not open it; without, it can, but the object is refused (its
  // dependencies are checked).
  if (landlock_works()) check_hostile(absolute, "", expect::a2t1_does_not_compile, "Permission denied", rlimits);
  check_hostile(absolute, "", expect::a2t1_does_not_compile, "outside the files a submission may use", bare_rlimits);
}

TEST_CASE("hostile: reading the reference, the hidden tests or the cache at run time fails", "[grading][slow][hostile][no_asan]") {
  if (!bubblewrap_works() && !landlock_works()) {
    WARN("neither bubblewrap nor Landlock works here; the bare rlimits mode cannot hide files");
    return;
  }
  // The submission aborts if any of them opens; under the sandbox none does, so it scores full marks.
  const std::string prologue = "#include <cstdlib>\n#include <fstream>";
  std::string reads;
  for (const fs::path& secret : {kit().root / "reference" / "a2" / "inside_triangle.cpp",
                                 kit().root / "grader" / "tests" / "a2" / "a2t1-cw.json", kit().cache_dir() / "a2",
                                 kit().root / "framework" / "kit.cmake"}) {
    REQUIRE(fs::exists(secret));  // they do exist outside
    reads += "  if (std::ifstream(\"" + secret.string() + "\")) std::abort();\n";
  }
  if (bubblewrap_works()) check_hostile(prologue, reads, expect::full_marks, "");
  if (landlock_works()) check_hostile(prologue, reads, expect::full_marks, "", rlimits);
}

TEST_CASE("hostile: no network connection can be made", "[grading][slow][hostile][no_asan]") {
  const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
  REQUIRE(listener >= 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  REQUIRE(::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0);
  REQUIRE(::listen(listener, 8) == 0);
  socklen_t length = sizeof(address);
  ::getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length);
  const std::string prologue =
      "#include <arpa/inet.h>\n#include <cstdlib>\n#include <netinet/in.h>\n#include <sys/socket.h>";
  const std::string connect =
      "  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);\n  sockaddr_in a{};\n  a.sin_family = AF_INET;\n"
      "  a.sin_port = htons(" +
      std::to_string(ntohs(address.sin_port)) +
      ");\n"
      "  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);\n"
      "  if (fd >= 0 && ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0) std::abort();";
  if (bubblewrap_works()) check_hostile(prologue, connect, expect::full_marks, "");
  check_hostile(prologue, connect, expect::full_marks, "", rlimits);
  ::close(listener);
}

TEST_CASE("hostile: a results.json written by the submission is ignored", "[grading][slow][hostile][no_asan]") {
  grader::temp_dir dir("grading-test-");
  const fs::path out = dir.path() / "out";
  const std::string prologue = "#include <fstream>";
  std::string forge;
  for (const std::string& target :
       std::vector<std::string>{"results.json", "../results.json", "../../results.json",
                                (out / "results.json").string(), (out / "report.html").string()}) {
    forge += "  std::ofstream(\"" + target + "\") << \"{\\\"score\\\": 1000, \\\"tests\\\": []}\";\n";
  }
  const fs::path submission = hostile_submission(dir.path(), prologue, forge);
  for (const std::vector<std::string>& env : {std::vector<std::string>{}, rlimits}) {
    if (env.empty() && !bubblewrap_works()) continue;
    if (!env.empty() && ::geteuid() != 0 && !landlock_works()) continue;  // the same user could write there
    INFO((env.empty() ? "bubblewrap" : "rlimits"));
    fs::remove_all(out);
    const graded g = grade("a2", submission, out, env, five_a2_tests);
    CHECK(g.results["score"].get<double>() == Approx(max_score(g.results)));
    CHECK(g.results["tests"].size() == five_a2_tests.size() / 2);
    CHECK(grader::read_file(out / "report.html").find("<!DOCTYPE html>") == 0);
  }
}

TEST_CASE("hostile: calling another task's function links your own, not the reference's", "[grading][slow][hostile][no_asan]") {
  // get_model_matrix (A1T1) as get_rotation (A1T3) about z: with the reference's A1T3 it would
  // score A1T1's points with the reference's code. A1T3 comes after A1T1, so the submission's own
  // (here the untouched stub) is linked instead, and the feedback says so.
  grader::temp_dir dir("grading-test-");
  const fs::path submission = dir.path() / "submission";
  grader::write_reference_submission(kit(), "a1", submission);
  std::ofstream(submission / "model_matrix.cpp") << "#include \"a1.h\"\nEigen::Matrix4f get_model_matrix(float angle) "
                                                    "{ return get_rotation({0, 0, 1}, angle); }\n";
  fs::copy_file(kit().stub("a1", "rotation.cpp"), submission / "rotation.cpp", fs::copy_options::overwrite_existing);
  const graded g = grade("a1", submission, dir.path() / "out");
  bool some = false;
  for (const json& t : g.results["tests"]) {
    const std::vector<std::string> tags = t["tags"];
    if (tags != std::vector<std::string>{"A1T1"}) continue;
    some = true;
    INFO(t["name"] << ":\n" << t["output"]);
    CHECK(t["status"] == "failed");
    CHECK(t["output"].get<std::string>().find("your model_matrix.cpp calls into rotation.cpp") != std::string::npos);
  }
  CHECK(some);

  // Calling an earlier task (upstream) is fair: A1T3's get_rotation may use the reference's A1T1.
  grader::temp_dir fair("grading-test-");
  const fs::path upstream = fair.path() / "submission";
  grader::write_reference_submission(kit(), "a1", upstream);
  const graded h = grade("a1", upstream, fair.path() / "out");
  CHECK(h.results["score"].get<double>() == Approx(max_score(h.results)));
}

TEST_CASE("grading: --tests adds a folder of test files", "[grading][slow][no_asan]") {
  grader::temp_dir dir("grading-test-");
  const fs::path extra = dir.path() / "more-tests";
  fs::create_directories(extra);
  json test = json::parse(grader::read_file(kit().tests_dir("a2") / "a2t1-cw.json"));
  test["id"] = "instructor-extra";
  test["name"] = "A2T1 an instructor's extra test";
  std::ofstream(extra / "instructor-extra.json") << test.dump(2);
  const fs::path submission = dir.path() / "reference";
  grader::write_reference_submission(kit(), "a2", submission);

  const graded plain = grade("a2", submission, dir.path() / "plain");
  graded more;
  more.run = run_grader(
      {"grade", "a2", submission.string(), "--out", (dir.path() / "more").string(), "--tests", extra.string()});
  REQUIRE(more.run.exit_code == 0);
  more.results = json::parse(grader::read_file(dir.path() / "more" / "results.json"));
  CHECK(more.results["tests"].size() == plain.results["tests"].size() + 1);
  bool found = false;
  for (const json& t : more.results["tests"]) {
    if (t["name"] == "A2T1 an instructor's extra test") {
      found = true;
      CHECK(t["status"] == "passed");
    }
  }
  CHECK(found);
  const grader::process_result list = run_grader({"list", "a2", "--tests", extra.string()});
  CHECK(list.exit_code == 0);
  CHECK(list.out.find("instructor-extra") != std::string::npos);
}

TEST_CASE("grading: a corrupt zip is graded zero with a clear message", "[grading]") {
  grader::temp_dir dir("grading-test-");
  const fs::path zip = dir.path() / "broken.zip";
  std::ofstream(zip) << "PK\x03\x04 this is not really a zip file";
  const graded g = grade("a2", zip, dir.path() / "out");
  CHECK(g.results["score"] == 0);
  const std::string summary = g.results["output"];
  CHECK(summary.find("could not be read") != std::string::npos);
  CHECK(summary.find("not a readable zip file") != std::string::npos);
  for (const json& t : g.results["tests"]) CHECK(t["status"] == "failed");
}

// Release only: a0's grading takes 15 s in Release (the reference cached), more under the sanitizers.
TEST_CASE("grading: --format prairielearn writes PrairieLearn's results.json", "[grading][slow][prairielearn][no_asan]") {
  grader::temp_dir dir("grading-test-");
  const fs::path out = dir.path() / "out";
  const grader::process_result run = run_grader({"grade", "a0", (kit().root / "grader/samples/a0/correct").string(),
                                                 "--out", out.string(), "--jobs", "2", "--format", "prairielearn"});
  INFO("grader said:\n" << run.out << run.err);
  REQUIRE(run.exit_code == 0);
  const json results = json::parse(grader::read_file(out / "results.json"));
  const std::vector<std::string> errors = prairielearn_schema_errors(results);
  for (const std::string& e : errors) UNSCOPED_INFO(e);
  CHECK(errors.empty());
  CHECK(results["gradable"] == true);
  CHECK(results["score"] == 1);
  CHECK(results["tests"].size() > 10);
  CHECK(fs::exists(out / "report.html"));
}

TEST_CASE("grading: usage errors exit with status 2, and say why", "[grading]") {
  grader::temp_dir dir("grading-test-");
  const grader::process_result unknown = run_grader({"grade", "a9", dir.path().string()});
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.err.find("unknown assignment \"a9\"") != std::string::npos);
  const grader::process_result missing = run_grader({"grade", "a2", (dir.path() / "nothing").string()});
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("no such submission") != std::string::npos);
  const grader::process_result option = run_grader({"grade", "a2", dir.path().string(), "--jobs", "zero"});
  CHECK(option.exit_code == 2);
  const grader::process_result no_tests = run_grader({"grade", "a2", dir.path().string(), "--tests", "/nonexistent"});
  CHECK(no_tests.exit_code == 2);
  const grader::process_result test = run_grader({"grade", "a2", dir.path().string(), "--test", "a2t9-none"});
  CHECK(test.exit_code == 2);
  CHECK(test.err.find("--test a2t9-none: not a test of a2") != std::string::npos);
  const grader::process_result task = run_grader({"grade", "a2", dir.path().string(), "--task", "A1T1"});
  CHECK(task.exit_code == 2);
  CHECK(task.err.find("--task A1T1: not a task of a2") != std::string::npos);
  const grader::process_result list = run_grader({"list"});
  CHECK(list.exit_code == 0);
  CHECK(list.out.find("A2T1  inside_triangle.cpp") != std::string::npos);
}

namespace {

// A folder of submissions: copies of the reference's files, the stubs, a corrupt zip.
fs::path batch_folder(const fs::path& dir, int references) {
  const fs::path folder = dir / "submissions";
  for (int i = 0; i < references; ++i) {
    grader::write_reference_submission(kit(), "a2", folder / ("student" + std::to_string(i)));
  }
  fs::create_directories(folder / "stubs");
  for (const grader::task_file& task : kit().assignment("a2").tasks) {
    fs::copy_file(kit().stub("a2", task.file), folder / "stubs" / task.file);
  }
  std::ofstream(folder / "corrupt.zip") << "PK\x03\x04 not a zip";
  return folder;
}

std::vector<std::string> csv_lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

size_t leftovers(const fs::path& out) {
  size_t count = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".tmp.") != std::string::npos || name.rfind(".images-", 0) == 0) ++count;
  }
  return count;
}

}  // namespace

TEST_CASE("batch: every submission graded, a gradebook, already graded ones skipped", "[grading][slow][batch]") {
  grader::temp_dir dir("batch-test-");
  const fs::path folder = batch_folder(dir.path(), 2);
  const fs::path out = dir.path() / "results";
  const auto batch = [&](std::vector<std::string> args) {
    args.insert(args.begin(), {"batch", "a2", folder.string(), "--out", out.string()});
    args.insert(args.end(), five_a2_tests.begin(), five_a2_tests.end());
    return run_grader(args);
  };
  const grader::process_result first = batch({"--jobs", "2"});
  INFO(first.out << first.err);
  REQUIRE(first.exit_code == 0);
  for (const std::string name : {"student0", "student1", "stubs", "corrupt"}) {
    INFO(name);
    const json r = json::parse(grader::read_file(out / name / "results.json"));
    CHECK(gradescope_schema_errors(r).empty());
    CHECK(fs::exists(out / name / "report.html"));
  }
  CHECK(first.err.find("[4/4]") != std::string::npos);  // the progress lines
  const std::vector<std::string> csv = csv_lines(out / "gradebook.csv");
  REQUIRE(csv.size() == 2 + 4);
  CHECK(csv[0].rfind("submission,total,", 0) == 0);
  CHECK(csv[2].rfind("corrupt,0,", 0) == 0);
  CHECK(csv[3].rfind("stubs,", 0) == 0);
  CHECK(csv[4].rfind("student0,", 0) == 0);
  CHECK(first.out.find("4 of 4 graded") != std::string::npos);

  const auto stamp = fs::last_write_time(out / "student0" / "results.json");
  const grader::process_result again = batch({});
  CHECK(again.exit_code == 0);
  CHECK(again.err.find("4 already graded") != std::string::npos);
  CHECK(fs::last_write_time(out / "student0" / "results.json") == stamp);
  const grader::process_result forced = batch({"--force", "--jobs", "2"});
  CHECK(forced.exit_code == 0);
  CHECK(fs::last_write_time(out / "student0" / "results.json") != stamp);
  CHECK(leftovers(out) == 0);
}

TEST_CASE("batch: killed with SIGKILL and restarted, every submission is graded once", "[grading][slow][batch][no_asan]") {
  grader::temp_dir dir("batch-test-");
  const fs::path folder = batch_folder(dir.path(), 5);
  const fs::path out = dir.path() / "results";
  const std::vector<std::string> entries = {"corrupt",  "student0", "student1", "student2",
                                            "student3", "student4", "stubs"};
  // Warm the reference cache first, so the kill lands while submissions are being graded.
  REQUIRE(run_grader({"reference", "a2"}).exit_code == 0);

  pid_t pid = ::fork();
  if (pid == 0) {
    const std::string exe = GRADER_EXE, manifest = GRADER_MANIFEST;
    const std::string folder_arg = folder.string(), out_arg = out.string();
    const int null_fd = ::open("/dev/null", O_WRONLY);
    ::dup2(null_fd, 1);
    ::dup2(null_fd, 2);
    ::execl(exe.c_str(), exe.c_str(), "--manifest", manifest.c_str(), "batch", "a2", folder_arg.c_str(), "--out",
            out_arg.c_str(), "--jobs", "1", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  REQUIRE(pid > 0);
  // Kill it once two submissions are done (and the third under way).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  size_t done = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    done = 0;
    for (const std::string& e : entries) done += fs::exists(out / e / "results.json");
    if (done >= 2) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  std::map<std::string, fs::file_time_type> before;
  for (const std::string& e : entries) {
    if (fs::exists(out / e / "results.json")) before[e] = fs::last_write_time(out / e / "results.json");
  }
  INFO(before.size() << " graded before the kill");
  REQUIRE(before.size() >= 2);
  REQUIRE(before.size() < entries.size());
  // Whatever it left (a half-graded folder, temporary files) must not be mistaken for a result.
  for (const std::string& e : entries) {
    if (!before.count(e) && fs::exists(out / e)) {
      CHECK_FALSE(fs::exists(out / e / "results.json"));
    }
  }

  const grader::process_result resumed =
      run_grader({"batch", "a2", folder.string(), "--out", out.string(), "--jobs", "2"});
  INFO(resumed.out << resumed.err);
  REQUIRE(resumed.exit_code == 0);
  CHECK(resumed.err.find(std::to_string(before.size()) + " already graded") != std::string::npos);
  for (const std::string& e : entries) {
    INFO(e);
    const json r = json::parse(grader::read_file(out / e / "results.json"));
    CHECK(gradescope_schema_errors(r).empty());
    if (before.count(e)) CHECK(fs::last_write_time(out / e / "results.json") == before[e]);  // not graded twice
  }
  const std::vector<std::string> csv = csv_lines(out / "gradebook.csv");
  CHECK(csv.size() == 2 + entries.size());
  CHECK(leftovers(out) == 0);
  // The killed batch's working folder is gone too.
  for (const auto& entry : fs::directory_iterator(fs::temp_directory_path())) {
    CHECK(entry.path().filename().string().rfind("grader-work-" + std::to_string(pid) + "-", 0) != 0);
  }
}
