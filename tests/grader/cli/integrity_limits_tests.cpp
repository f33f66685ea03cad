// Whole gradings against the limits of a test's run and the batch's own files (docs/instructors/grader.md,
// "Limits"; docs/instructors/README.md, "Batch"): processes that together use more memory than a test
// may, and a batch of submissions whose names collide with the gradebook, look like spreadsheet
// formulas or are not UTF-8.
#include <catch2/catch.hpp>
#include <fstream>

#include "common/atomic_file.h"
#include "sandbox/cgroup.h"
#include "grading_helpers.h"
#include "common/temp_dir.h"
#include "test_zip.h"

using namespace grading_test;

namespace {

// Each byte sequence a well-formed UTF-8 text.
bool valid_utf8(const std::string& text) {
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const size_t length = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (length == 0 || i + length > text.size()) return false;
    for (size_t k = 1; k < length; ++k) {
      if ((static_cast<unsigned char>(text[i + k]) >> 6) != 2) return false;
    }
    i += length;
  }
  return true;
}

// The cells of a CSV line (RFC 4180: quotes, doubled quotes inside).
std::vector<std::string> raw_cells(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      cells.back() += c;
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

}  // namespace

TEST_CASE("limits: processes of one test that together use too much memory fail it as out of memory",
          "[grading][slow][hostile][limits][no_asan]") {
  // (no_asan: the sanitizers' build has a memory limit of its own, 3 GiB)
  if (grader::run_cgroup::available() == grader::cgroup_kind::none) {
    WARN("no writable cgroups here: only each process's own limits hold");
    return;
  }
  // Six processes, each touching 300 MiB (below a process's 1 GiB of address space), at once.
  const std::string prologue = "#include <cstdlib>\n#include <unistd.h>\n#include <sys/wait.h>";
  const std::string hog =
      "  for (int i = 0; i < 6; ++i) {\n"
      "    if (::fork() == 0) {\n"
      "      char* block = static_cast<char*>(std::malloc(300u << 20));\n"
      "      for (unsigned at = 0; block && at < (300u << 20); at += 4096) block[at] = 1;\n"
      "      asm volatile(\"\" : : \"r\"(block) : \"memory\");\n"
      "      ::sleep(2);\n"
      "      std::_Exit(0);\n"
      "    }\n"
      "  }\n"
      "  while (::wait(nullptr) > 0) {}";
  if (bubblewrap_works()) check_hostile(prologue, hog, expect::a2t1_fails_at_run_time, "ran out of memory");
  check_hostile(prologue, hog, expect::a2t1_fails_at_run_time, "ran out of memory", rlimits);
}

TEST_CASE("batch: submissions named like the gradebook, like formulas or not in UTF-8: every row, no formula",
          "[grading][slow][batch]") {
  grader::temp_dir dir("batch-test-");
  const fs::path folder = dir.path() / "submissions";
  const std::vector<std::string> folders = {"=HYPERLINK(\"evil.example\",\"click\")",
                                            "+1",
                                            "-2",
                                            "@x",
                                            "\tcell",
                                            "bad\xff\xfe"
                                            "name",
                                            "gradebook.csv"};
  for (const std::string& name : folders) fs::create_directories(folder / name);  // empty: the stubs
  write_test_zip(folder / "gradebook.csv.zip", {{"notes.txt", "nothing here\n"}});
  const fs::path out = dir.path() / "out";
  const grader::process_result r =
      run_grader({"batch", "a0", folder.string(), "--out", out.string(), "--test", "a0t1-angles"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  REQUIRE(fs::is_regular_file(out / "gradebook.csv"));
  const std::string csv = grader::read_file(out / "gradebook.csv");
  INFO(csv);
  CHECK(valid_utf8(csv));
  std::vector<std::string> lines;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  REQUIRE(lines.size() == 2 + folders.size() + 1);  // the header, the points, a row each
  size_t graded = 0;
  for (size_t k = 2; k < lines.size(); ++k) {
    const std::vector<std::string> cells = raw_cells(lines[k]);
    REQUIRE(cells.size() >= 2);
    if (cells[1] != "not graded") ++graded;
    for (const std::string& cell : cells) {
      INFO(cell);
      CHECK((cell.empty() || std::string("=+-@\t\r").find(cell[0]) == std::string::npos));
    }
  }
  CHECK(graded == folders.size() + 1);
  // Each name where a spreadsheet would take it for a formula is text: a leading '.
  CHECK(csv.find("\"'=HYPERLINK(\"\"evil.example\"\",\"\"click\"\")\"") != std::string::npos);
  CHECK(csv.find("\"'+1\"") != std::string::npos);
  CHECK(csv.find("\"'@x\"") != std::string::npos);
  CHECK(csv.find("bad%FF%FEname") != std::string::npos);
  // The gradebook's own name is no submission's: the zip keeps its whole name, the folder gets a "_".
  CHECK(fs::is_regular_file(out / "gradebook.csv.zip" / "results.json"));
  CHECK(fs::is_regular_file(out / "gradebook.csv_" / "results.json"));
}
