// What the grader writes: results.json in Gradescope's format (checked by gradescope_schema.h,
// which must itself catch a wrong file) and in PrairieLearn's (prairielearn_schema.h, the same), report.html self-contained, gradebook.csv a table, and
// every file written atomically.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <thread>

#include "common/atomic_file.h"
#include "common/content_hash.h"
#include "results/gradebook.h"
#include "gradescope_schema.h"
#include "common/manifest.h"
#include "results/prairielearn_results.h"
#include "prairielearn_schema.h"
#include "grading/reference_cache.h"
#include "results/report.h"
#include "results/gradescope_results.h"
#include "results/results_file.h"
#include "results/scoring.h"
#include "common/temp_dir.h"

namespace fs = std::filesystem;
using namespace grader;

namespace {

test_spec spec(const std::string& id, const std::string& name, const std::string& task, double points,
               visibility v = visibility::hidden) {
  test_spec t;
  t.id = id;
  t.name = name;
  t.tasks = {task};
  t.points = points;
  t.visibility = v;
  return t;
}

assignment_info a2() {
  assignment_info a;
  a.name = "a2";
  a.tasks = {{"A2T1", "inside_triangle.cpp", ""}, {"A2T2", "rasterize_triangle.cpp", ""}};
  return a;
}

grading_result sample_result(const fs::path& image) {
  grading_result r;
  r.assignment = "a2";
  r.submission = "alice.zip";
  r.sandbox = "bubblewrap";
  r.execution_time = 3.25;
  r.missing_files = {"rasterize_triangle_msaa.cpp"};
  r.unknown_files = {"notes.txt"};
  test_result passed;
  passed.spec = spec("a2t1-ccw", "A2T1 points inside", "A2T1", 2, visibility::visible);
  passed.score = 2;
  passed.status = test_status::passed;
  passed.output = "All 14 points right.";
  test_result failed;
  failed.spec = spec("a2t2-thin", "A2T2 thin <triangles> & \"slivers\"", "A2T2", 3, visibility::after_published);
  failed.score = 1.5;
  failed.status = test_status::failed;
  failed.output = "12 pixels missing <script>alert(1)</script>\n\xff\xfe invalid UTF-8 from a student's stderr";
  failed.mistake = "depth_reversed";
  failed.images = {{image, image, image}};
  test_result other;
  other.spec = spec("a2t2-small", "A2T2 small", "A2T2", 2, visibility::hidden);
  other.status = test_status::failed;
  other.output = "the hidden input: a triangle at (3.25, 7.5)";
  r.tests = {passed, failed, other};
  return r;
}

fs::path tiny_png(const fs::path& dir) {
  // A 1 x 1 PNG (the bytes of a valid file; the report only embeds them).
  static const unsigned char png[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00,
      0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x06, 0x00, 0x00, 0x00, 0x1f, 0x15, 0xc4, 0x89, 0x00, 0x00, 0x00,
      0x0d, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8, 0xcf, 0xc0, 0xf0, 0x1f, 0x00, 0x05, 0x00, 0x01, 0xff,
      0x89, 0x99, 0x3d, 0x1d, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  const fs::path file = dir / "tiny.png";
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(png), sizeof(png));
  return file;
}

}  // namespace

TEST_CASE("results.json: Gradescope's fields, numbered by task, invalid UTF-8 replaced", "[results]") {
  temp_dir dir("results-test-");
  const grading_result r = sample_result(tiny_png(dir.path()));
  write_results(dir.path(), r, a2());
  const nlohmann::json j = nlohmann::json::parse(read_file(dir.path() / "results.json"));
  const std::vector<std::string> errors = gradescope_schema_errors(j);
  for (const std::string& e : errors) UNSCOPED_INFO(e);
  CHECK(errors.empty());
  CHECK(j["score"] == 3.5);
  CHECK(j["execution_time"] == 3.25);
  CHECK(j["stdout_visibility"] == "hidden");
  REQUIRE(j["tests"].size() == 3);
  CHECK(j["tests"][0]["number"] == "1.1");
  CHECK(j["tests"][1]["number"] == "2.1");
  CHECK(j["tests"][2]["number"] == "2.2");
  CHECK(j["tests"][1]["visibility"] == "after_published");
  CHECK(j["tests"][2]["visibility"] == "hidden");
  CHECK(j["tests"][2]["output"] == "the hidden input: a triangle at (3.25, 7.5)");  // instructors see it
  CHECK(j["tests"][1]["tags"] == nlohmann::json({"A2T2", "mistake:depth_reversed"}));
  const std::string summary = j["output"];
  CHECK(summary.find("rasterize_triangle_msaa.cpp") != std::string::npos);
  CHECK(summary.find("notes.txt") != std::string::npos);
  CHECK(summary.find("bubblewrap") != std::string::npos);
}

TEST_CASE("the schema check catches what Gradescope would reject", "[results]") {
  temp_dir dir("results-test-");
  const nlohmann::json good = results_json(sample_result(tiny_png(dir.path())), a2());
  REQUIRE(gradescope_schema_errors(good).empty());
  const auto broken = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = good;
    edit(j);
    return gradescope_schema_errors(j);
  };
  CHECK_FALSE(broken([](nlohmann::json& j) { j["tests"][0]["visibility"] = "public"; }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j["tests"][0]["status"] = "ok"; }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j["tests"][0]["number"] = 1; }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j["tests"][1]["score"] = 7; }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j["score"] = 99; }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j["grade"] = 1; }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j.erase("stdout_visibility"); }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j["tests"][0]["tags"] = "A2T1"; }).empty());
}

TEST_CASE("results.json for PrairieLearn: its fields, the same score as a fraction, hidden feedback left out",
          "[results][prairielearn]") {
  temp_dir dir("results-test-");
  grading_result r = sample_result(tiny_png(dir.path()));
  r.tests[1].spec.visibility = visibility::visible;  // its images are shown
  write_results(dir.path(), r, a2(), results_format::prairielearn);
  const std::string text = read_file(dir.path() / "results.json");
  const nlohmann::json j = nlohmann::json::parse(text);
  const std::vector<std::string> errors = prairielearn_schema_errors(j, max_points(r));
  for (const std::string& e : errors) UNSCOPED_INFO(e);
  CHECK(errors.empty());
  CHECK(j["gradable"] == true);
  CHECK(j["score"].get<double>() == Approx(3.5 / 7));  // total_score over max_points, as Gradescope's 3.5 of 7
  CHECK(j["message"] == "a2: 3.5 of 7 points.");
  REQUIRE(j["tests"].size() == 3);
  CHECK(j["tests"][0]["points"] == 2);
  CHECK(j["tests"][0]["max_points"] == 2);
  CHECK(j["tests"][0]["output"] == "All 14 points right.");
  CHECK(j["tests"][1]["points"] == 1.5);
  CHECK(j["tests"][1]["description"] == "Test 2.1, task A2T2.");
  CHECK(j["tests"][1]["message"] == "Failed: classic mistake recognised: depth_reversed.");
  REQUIRE(j["tests"][1]["images"].size() == 3);
  CHECK(j["tests"][1]["images"][0]["label"] == "Yours");
  CHECK(j["tests"][1]["images"][2]["label"] == "Difference");
  CHECK(j["tests"][1]["images"][0]["url"].get<std::string>().rfind("data:image/png;base64,iVBORw0KGgo", 0) == 0);
  // A hidden test: its name and points, nothing of its feedback (PrairieLearn shows every field).
  CHECK(j["tests"][2]["name"] == "A2T2 small");
  CHECK(j["tests"][2]["output"] == "");
  CHECK(j["tests"][2]["images"].empty());
  CHECK(text.find("the hidden input") == std::string::npos);
  const std::string summary = j["output"];
  CHECK(summary.find("rasterize_triangle_msaa.cpp") != std::string::npos);
  // Not visible on Gradescope until published: here, too, its score only.
  grading_result later = r;
  later.tests[1].spec.visibility = visibility::after_published;
  const nlohmann::json l = prairielearn_results_json(later, a2());
  CHECK(l["tests"][1]["images"].empty());
  CHECK(l["tests"][1]["output"] == "");
}

TEST_CASE("results.json for PrairieLearn: bonus points never lift the score above 1, and unreadable is not gradable",
          "[results][prairielearn]") {
  temp_dir dir("results-test-");
  grading_result r = sample_result(tiny_png(dir.path()));
  test_result bonus;
  bonus.spec = spec("a2t2-extra", "A2T2 extra", "A2T2", 4, visibility::visible);
  bonus.spec.bonus = true;
  bonus.score = 4;
  bonus.status = test_status::passed;
  r.tests.push_back(bonus);  // 7.5 points of 7 possible
  const nlohmann::json j = prairielearn_results_json(r, a2());
  CHECK(prairielearn_schema_errors(j, max_points(r)).empty());
  CHECK(j["score"] == 1);
  CHECK(j["tests"][3]["description"].get<std::string>().find("bonus") != std::string::npos);

  grading_result unreadable = sample_result(tiny_png(dir.path()));
  unreadable.unreadable = "not a readable zip file";
  const nlohmann::json u = prairielearn_results_json(unreadable, a2());
  CHECK(prairielearn_schema_errors(u).empty());
  CHECK(u["gradable"] == false);
  CHECK_FALSE(u.contains("score"));
  CHECK(u["format_errors"] == nlohmann::json::array({"not a readable zip file"}));
}

TEST_CASE("results.json for PrairieLearn: images within the size budget, the rest named as left out",
          "[results][prairielearn]") {
  temp_dir dir("results-test-");
  const fs::path big = dir.path() / "big.png";  // the bytes are only embedded, never decoded
  std::ofstream(big, std::ios::binary) << std::string(100 * 1024, '\x89');
  grading_result r = sample_result(tiny_png(dir.path()));
  r.tests.clear();
  for (int i = 0; i < 6; ++i) {
    test_result t;
    t.spec = spec("a2t2-" + std::to_string(i), "A2T2 picture " + std::to_string(i), "A2T2", 1, visibility::visible);
    t.status = test_status::failed;
    t.images = {{big, big, big}};
    r.tests.push_back(t);
  }
  const nlohmann::json j = prairielearn_results_json(r, a2());
  CHECK(prairielearn_schema_errors(j).empty());
  CHECK(j.dump().size() < kPrairieLearnImageBytes + 64 * 1024);
  size_t shown = 0;
  for (const nlohmann::json& t : j["tests"]) shown += t["images"].size();
  CHECK(shown == 3);  // one triple of 3 x 137 KB of base64 fits in 600 KiB, two do not
  CHECK(j["message"].get<std::string>().find("images of 5 comparisons are left out") != std::string::npos);
}

TEST_CASE("the PrairieLearn schema check catches what PrairieLearn's docs rule out", "[results][prairielearn]") {
  temp_dir dir("results-test-");
  grading_result r = sample_result(tiny_png(dir.path()));
  r.tests[1].spec.visibility = visibility::visible;
  const nlohmann::json good = prairielearn_results_json(r, a2());
  REQUIRE(prairielearn_schema_errors(good, 7).empty());
  const auto broken = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = good;
    edit(j);
    return prairielearn_schema_errors(j, 7);
  };
  CHECK_FALSE(broken([](nlohmann::json& j) { j["score"] = 3.5; }).empty());   // points, not a fraction
  CHECK_FALSE(broken([](nlohmann::json& j) { j["score"] = 0.75; }).empty());  // not the tests' sum
  CHECK_FALSE(broken([](nlohmann::json& j) { j.erase("score"); }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j["gradable"] = "yes"; }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j["tests"][0]["points"] = 3; }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j["tests"][0]["points"] = -1; }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j["tests"][0]["max_points"] = "2"; }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j["tests"][0]["score"] = 2; }).empty());  // Gradescope's name
  CHECK_FALSE(broken([](nlohmann::json& j) { j["tests"][0].erase("name"); }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j["tests"][1]["images"][0]["url"] = "images/a_yours.png"; }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j["tests"][1]["images"][0]["url"] = "data:image/png;base64,@@"; }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j["tests"][1]["images"][0] = "data:image/png;base64,iVBO"; }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j["tests"][1]["images"][0].erase("label"); }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j["visibility"] = "visible"; }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j["format_errors"] = {"x"}; }).empty());
  CHECK_FALSE(broken([](nlohmann::json& j) { j["output"] = std::string(1100 * 1000, 'x'); }).empty());
  CHECK_FALSE(prairielearn_schema_errors(results_json(r, a2())).empty());  // Gradescope's file is not PrairieLearn's
}

TEST_CASE("report.html: self-contained, images embedded, student text escaped", "[report]") {
  temp_dir dir("report-test-");
  const grading_result r = sample_result(tiny_png(dir.path()));
  write_report(dir.path(), r, a2());
  const std::string html = read_file(dir.path() / "report.html");
  CHECK(html.find("<!DOCTYPE html>") == 0);
  CHECK(html.find("3.5 / 7 points") != std::string::npos);
  CHECK(html.find("data:image/png;base64,iVBORw0KGgo") != std::string::npos);
  CHECK(html.find("<script>") == std::string::npos);
  CHECK(html.find("&lt;script&gt;") != std::string::npos);
  CHECK(html.find("thin &lt;triangles&gt; &amp; &quot;slivers&quot;") != std::string::npos);
  CHECK(html.find("depth_reversed") != std::string::npos);
  // A hidden test: its name and score, not its feedback.
  CHECK(html.find("A2T2 small") != std::string::npos);
  CHECK(html.find("the hidden input") == std::string::npos);
  // Nothing fetched from elsewhere.
  CHECK(html.find("src=\"http") == std::string::npos);
  CHECK(html.find("<link") == std::string::npos);
}

TEST_CASE("base64 as RFC 4648 has it", "[report]") {
  CHECK(base64("") == "");
  CHECK(base64("f") == "Zg==");
  CHECK(base64("fo") == "Zm8=");
  CHECK(base64("foo") == "Zm9v");
  CHECK(base64("foobar") == "Zm9vYmFy");
}

TEST_CASE("gradebook.csv: a row per submission, a column per test, quoted where needed", "[gradebook]") {
  temp_dir dir("gradebook-test-");
  const grading_result r = sample_result(tiny_png(dir.path()));
  make_folder(dir.path() / "alice");
  write_results(dir.path() / "alice", r, a2());
  std::vector<test_spec> tests;
  for (const test_result& t : r.tests) tests.push_back(t.spec);
  const std::vector<gradebook_row> rows = read_gradebook(dir.path(), {"alice", "bob, jr."}, tests);
  const std::string csv = gradebook_csv(rows, tests);
  CHECK(csv ==
        "submission,total,a2t1-ccw,a2t2-thin,a2t2-small,mistakes\n"
        "(points),7,2,3,2,\n"
        "alice,3.5,2,1.5,0,depth_reversed\n"
        "\"bob, jr.\",not graded,,,,\n");
  CHECK(csv_field("say \"hi\"") == "\"say \"\"hi\"\"\"");
}

TEST_CASE("write_file_atomic: readers see the old or the new file, never a part, and no temporary is left", "[atomic]") {
  temp_dir dir("atomic-test-");
  const fs::path file = dir.path() / "results.json";
  const std::string a(1 << 20, 'a'), b(1 << 20, 'b');
  write_file_atomic(file, a);
  bool torn = false;
  std::thread reader([&] {
    for (int i = 0; i < 200; ++i) {
      const std::string seen = read_file(file);
      if (seen != a && seen != b) torn = true;
    }
  });
  for (int i = 0; i < 50; ++i) write_file_atomic(file, i % 2 ? a : b);
  reader.join();
  CHECK_FALSE(torn);
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir.path())) files += entry.is_regular_file();
  CHECK(files == 1);
  CHECK_THROWS(write_file_atomic(dir.path() / "no-such-folder" / "x", "x"));
}

TEST_CASE("content_hash: names and contents both count", "[cache]") {
  temp_dir dir("hash-test-");
  std::ofstream(dir.path() / "a.cpp") << "int a;";
  const std::string first = content_hash().add_tree(dir.path()).hex();
  CHECK(first == content_hash().add_tree(dir.path()).hex());
  std::ofstream(dir.path() / "a.cpp") << "int b;";
  const std::string second = content_hash().add_tree(dir.path()).hex();
  CHECK(second != first);
  fs::rename(dir.path() / "a.cpp", dir.path() / "b.cpp");
  CHECK(content_hash().add_tree(dir.path()).hex() != second);
  CHECK(content_hash().add("ab").add("c").hex() != content_hash().add("a").add("bc").hex());
}

TEST_CASE("the manifest names every assignment's task files and ids from the stubs' markers", "[manifest]") {
  const manifest m = load_manifest(GRADER_MANIFEST);
  const assignment_info& a = m.assignment("a2");
  REQUIRE(a.tasks.size() == 3);
  CHECK(a.tasks[0].id == "A2T1");
  CHECK(a.tasks[0].file == "inside_triangle.cpp");
  CHECK(a.upstream == std::vector<std::string>{"a1"});
  CHECK(a.fills_triangles);
  CHECK(m.assignment("a1").tasks[2].id == "A1T3");
  const auto linked = m.linked_tasks("a2");
  REQUIRE(linked.size() == 7);
  CHECK(linked.front().first == "a1");  // upstream first, as kit_task_sources
  CHECK(m.with_upstream("a3") == std::vector<std::string>{"a1", "a2", "a3"});  // what a3's Gradescope zip holds
  CHECK(fs::exists(m.framework_archive.parent_path()));
  CHECK_THROWS_AS(m.assignment("a9"), std::invalid_argument);
}

TEST_CASE("the reference cache's key changes with reference/, framework/, the drivers and the headers", "[cache]") {
  // A miniature repository: the key reads these folders, the manifest and the framework archive.
  temp_dir dir("cache-key-test-");
  const fs::path root = dir.path();
  for (const char* folder : {"reference/a2", "framework/course", "grader/drivers", "assignments/a2"}) {
    fs::create_directories(root / folder);
  }
  std::ofstream(root / "reference/a2/inside_triangle.cpp") << "// reference\n";
  std::ofstream(root / "framework/course/rasterizer.h") << "// framework\n";
  std::ofstream(root / "grader/drivers/a2_driver.cpp") << "// driver\n";
  std::ofstream(root / "assignments/a2/a2.h") << "// header\n";
  std::ofstream(root / "assignments/a2/inside_triangle.cpp") << "// a stub (its object is cached too)\n";
  std::ofstream(root / "assignments/a2/main.cpp") << "// not a task file: not part of the key\n";
  std::ofstream(root / "manifest.json") << "{}";
  std::ofstream(root / "libkit_course.a") << "archive";
  manifest m;
  m.file = root / "manifest.json";
  m.root = root;
  m.framework_archive = root / "libkit_course.a";
  assignment_info a;
  a.name = "a2";
  a.tasks = {{"A2T1", "inside_triangle.cpp", ""}};
  a.include_dirs = {root / "assignments/a2"};
  m.assignments["a2"] = a;

  std::vector<std::string> keys = {reference_hash(m, "a2")};
  CHECK(reference_hash(m, "a2") == keys[0]);
  std::ofstream(root / "assignments/a2/main.cpp") << "// the app changed\n";
  CHECK(reference_hash(m, "a2") == keys[0]);
  for (const char* file :
       {"reference/a2/inside_triangle.cpp", "framework/course/rasterizer.h", "grader/drivers/a2_driver.cpp",
        "assignments/a2/a2.h", "assignments/a2/inside_triangle.cpp", "manifest.json", "libkit_course.a"}) {
    INFO(file);
    std::ofstream(root / file, std::ios::app) << "// changed\n";
    const std::string key = reference_hash(m, "a2");
    CHECK(std::find(keys.begin(), keys.end(), key) == keys.end());
    keys.push_back(key);
  }
}
