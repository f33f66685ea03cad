// Intake: a folder, a .zip or a single file into the staging folder (known task files copied,
// unknown ones listed, missing ones the untouched stub), and every kind of bad zip refused with
// a message a student understands.
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "common/atomic_file.h"
#include "grading/intake.h"
#include "common/manifest.h"
#include "sandbox/sandbox.h"
#include "common/temp_dir.h"
#include "test_zip.h"
#include "grading/zip_archive.h"

namespace fs = std::filesystem;
using grader::staged_submission;
using grader::submission_error;

namespace {

const grader::manifest& kit() {
  static const grader::manifest m = grader::load_manifest(GRADER_MANIFEST);
  return m;
}

void write(const fs::path& file, const std::string& content) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << content;
}

struct intake_run {
  grader::temp_dir dir{"intake-test-"};
  fs::path staging = dir.path() / "staging";
  fs::path scratch = dir.path() / "scratch";
  intake_run() {
    grader::make_folder(staging);
    grader::make_folder(scratch);
  }
  staged_submission operator()(const fs::path& submission) {
    return grader::intake(submission, kit(), kit().assignment("a2"), staging, scratch, grader::sandbox::instance());
  }
};

bool has(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

std::string stub(const std::string& file) { return grader::read_file(kit().stub("a2", file)); }

// The message of the submission_error intake throws (empty when it does not throw).
std::string refusal(intake_run& run, const fs::path& submission) {
  try {
    run(submission);
  } catch (const submission_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("intake: a folder: task files copied, others listed as unknown, missing ones are the stub", "[intake]") {
  intake_run run;
  const fs::path submission = run.dir.path() / "alice";
  write(submission / "inside_triangle.cpp", "// alice's A2T1\n");
  write(submission / "notes.txt", "hello");
  write(submission / "build" / "a2", "binary");
  const staged_submission s = run(submission);
  CHECK(grader::read_file(run.staging / "inside_triangle.cpp") == "// alice's A2T1\n");
  CHECK(s.from_submission.at("inside_triangle.cpp"));
  CHECK_FALSE(s.from_submission.at("rasterize_triangle.cpp"));
  CHECK(grader::read_file(run.staging / "rasterize_triangle.cpp") == stub("rasterize_triangle.cpp"));
  CHECK(grader::read_file(run.staging / "rasterize_triangle_msaa.cpp") == stub("rasterize_triangle_msaa.cpp"));
  CHECK(s.missing_files == std::vector<std::string>{"rasterize_triangle.cpp", "rasterize_triangle_msaa.cpp"});
  CHECK(has(s.unknown_files, "notes.txt"));
  CHECK(has(s.unknown_files, "build/a2"));
  // Only the task files are staged.
  size_t staged = 0;
  for (const auto& entry : fs::directory_iterator(run.staging)) staged += entry.is_regular_file();
  CHECK(staged == 3);
}

TEST_CASE("intake: the shallowest copy of a task file wins, the others are listed", "[intake]") {
  intake_run run;
  const fs::path submission = run.dir.path() / "bob";
  write(submission / "a2" / "inside_triangle.cpp", "// the one in a2/\n");
  write(submission / "a2" / "old" / "inside_triangle.cpp", "// an older copy\n");
  const staged_submission s = run(submission);
  CHECK(grader::read_file(run.staging / "inside_triangle.cpp") == "// the one in a2/\n");
  CHECK(has(s.unknown_files, "a2/old/inside_triangle.cpp"));
  REQUIRE(s.notes.size() == 1);
  CHECK(s.notes[0].find("another copy") != std::string::npos);
}

TEST_CASE("intake: a symbolic link named like a task file is not followed", "[intake]") {
  intake_run run;
  const fs::path submission = run.dir.path() / "carol";
  fs::create_directories(submission);
  fs::create_symlink(fs::path(KIT_ROOT) / "reference" / "a2" / "inside_triangle.cpp",
                     submission / "inside_triangle.cpp");
  const staged_submission s = run(submission);
  CHECK(grader::read_file(run.staging / "inside_triangle.cpp") == stub("inside_triangle.cpp"));
  CHECK(has(s.missing_files, "inside_triangle.cpp"));
  REQUIRE(s.notes.size() == 1);
  CHECK(s.notes[0].find("symbolic link") != std::string::npos);
}

TEST_CASE("intake: a single source file", "[intake]") {
  intake_run run;
  const fs::path file = run.dir.path() / "rasterize_triangle.cpp";
  write(file, "// only A2T2\n");
  const staged_submission s = run(file);
  CHECK(grader::read_file(run.staging / "rasterize_triangle.cpp") == "// only A2T2\n");
  CHECK(s.missing_files == std::vector<std::string>{"inside_triangle.cpp", "rasterize_triangle_msaa.cpp"});

  intake_run other;
  const fs::path unknown = other.dir.path() / "solution.cpp";
  write(unknown, "// not a task file's name\n");
  const staged_submission t = other(unknown);
  CHECK(t.missing_files.size() == 3);
  CHECK(t.unknown_files == std::vector<std::string>{"solution.cpp"});
}

TEST_CASE("intake: a zip with a top-level folder and archiver noise", "[intake][zip]") {
  intake_run run;
  const fs::path zip = run.dir.path() / "dave.zip";
  write_test_zip(zip, {{"dave/", ""},
                       {"dave/inside_triangle.cpp", "// dave's A2T1\n", 0100644},
                       {"dave/rasterize_triangle.cpp", "// dave's A2T2\n"},
                       {"dave/README.txt", "read me"},
                       {"__MACOSX/dave/._inside_triangle.cpp", "resource fork"}});
  const staged_submission s = run(zip);
  CHECK(grader::read_file(run.staging / "inside_triangle.cpp") == "// dave's A2T1\n");
  CHECK(grader::read_file(run.staging / "rasterize_triangle.cpp") == "// dave's A2T2\n");
  CHECK(s.missing_files == std::vector<std::string>{"rasterize_triangle_msaa.cpp"});
  CHECK(s.unknown_files == std::vector<std::string>{"dave/README.txt"});
}

TEST_CASE("intake: a corrupt or truncated zip is a clear error", "[intake][zip]") {
  intake_run run;
  const fs::path garbage = run.dir.path() / "garbage.zip";
  write(garbage, std::string("PK\x03\x04", 4) + std::string(200, 'x'));
  CHECK(refusal(run, garbage).find("not a readable zip file") != std::string::npos);

  const fs::path good = run.dir.path() / "good.zip";
  write_test_zip(good, {{"inside_triangle.cpp", "// fine\n"}});
  const std::string bytes = grader::read_file(good);
  const fs::path truncated = run.dir.path() / "truncated.zip";
  write(truncated, bytes.substr(0, bytes.size() - 30));
  CHECK(refusal(run, truncated).find("not a readable zip file") != std::string::npos);

  // A directory that is fine but data that is not: unzip's CRC check catches it.
  std::string damaged = bytes;
  damaged[30 + std::string("inside_triangle.cpp").size() + 2] ^= 0x55;
  const fs::path bad_crc = run.dir.path() / "bad_crc.zip";
  write(bad_crc, damaged);
  CHECK(refusal(run, bad_crc).find("could not be unpacked") != std::string::npos);
}

TEST_CASE("intake: zip entries that would leave the folder are refused", "[intake][zip]") {
  intake_run run;
  const struct {
    std::string name, expected;
  } cases[] = {{"../inside_triangle.cpp", "\"..\""},
               {"a2/../../evil.cpp", "\"..\""},
               {"/etc/inside_triangle.cpp", "absolute"},
               {"..\\windows.cpp", "\"..\""},
               {"C:/x.cpp", "drive letter"}};
  for (const auto& c : cases) {
    INFO(c.name);
    const fs::path zip = run.dir.path() / "slip.zip";
    write_test_zip(zip, {{"inside_triangle.cpp", "// fine\n"}, {c.name, "// escaping\n"}});
    const std::string message = refusal(run, zip);
    CHECK(message.find(c.name) != std::string::npos);
    CHECK(message.find(c.expected) != std::string::npos);
  }
  // Nothing was written next to the scratch folder.
  CHECK_FALSE(fs::exists(run.dir.path() / "inside_triangle.cpp"));
  CHECK_FALSE(fs::exists(run.dir.path() / "evil.cpp"));
}

TEST_CASE("intake: symbolic links and encrypted entries in a zip are refused", "[intake][zip]") {
  intake_run run;
  const fs::path link = run.dir.path() / "link.zip";
  write_test_zip(link, {{"inside_triangle.cpp", "/work/main/reference/a2/inside_triangle.cpp", 0120777}});
  CHECK(refusal(run, link).find("symbolic link") != std::string::npos);
  const fs::path locked = run.dir.path() / "locked.zip";
  test_zip_entry entry{"inside_triangle.cpp", "secret"};
  entry.encrypted = true;
  write_test_zip(locked, {entry});
  CHECK(refusal(run, locked).find("encrypted") != std::string::npos);
}

TEST_CASE("intake: the size of a zip is capped", "[intake][zip]") {
  grader::temp_dir dir("intake-test-");
  const fs::path zip = dir.path() / "big.zip";
  write_test_zip(zip, {{"inside_triangle.cpp", std::string(3000, 'x')}, {"data.bin", std::string(3000, 'y')}});
  grader::zip_limits limits;
  limits.total_bytes = 8000;
  CHECK_NOTHROW(grader::read_zip_directory(zip, limits));
  limits.total_bytes = 5000;
  try {
    grader::read_zip_directory(zip, limits);
    FAIL("a zip over the cap was accepted");
  } catch (const submission_error& e) {
    CHECK(std::string(e.what()).find("larger than 5000 bytes") != std::string::npos);
  }
  // A small file whose directory promises a lot (a zip bomb) is refused before anything is unpacked.
  const fs::path bomb = dir.path() / "bomb.zip";
  test_zip_entry big{"data.bin", "tiny"};
  big.claimed_size = 4000000000ll;
  write_test_zip(bomb, {big});
  try {
    grader::read_zip_directory(bomb);
    FAIL("a zip bomb was accepted");
  } catch (const submission_error& e) {
    CHECK(std::string(e.what()).find("unpacks to more than 32 MiB") != std::string::npos);
  }
  limits = {};
  limits.entries = 1;
  CHECK_THROWS_AS(grader::read_zip_directory(zip, limits), submission_error);
}

TEST_CASE("intake: a task file larger than the cap is ignored (the stub is used)", "[intake]") {
  intake_run run;
  const fs::path submission = run.dir.path() / "erin";
  write(submission / "inside_triangle.cpp", std::string(2 << 20, '/'));
  const staged_submission s = run(submission);
  CHECK(has(s.missing_files, "inside_triangle.cpp"));
  REQUIRE(s.notes.size() == 1);
  CHECK(s.notes[0].find("larger than") != std::string::npos);
}

TEST_CASE("intake: a submission that does not exist is a usage error", "[intake]") {
  intake_run run;
  CHECK_THROWS_AS(run(run.dir.path() / "nobody"), std::invalid_argument);
}

// The kit's own samples (grader/samples/<a>/<mistake>/) hold only the files they change: intake
// stages the sibling correct/ under them (sample_overlay.h). The same folder anywhere else is a
// student's, and is never overlaid.
TEST_CASE("intake: a sample of the kit's grader/samples/ is overlaid on correct/, the same folder elsewhere is not",
          "[intake][samples]") {
  const fs::path samples = kit().root / "grader" / "samples" / "a2";
  const fs::path sample = samples / "half_pixel_off";
  const auto correct = [&](const std::string& file) { return grader::read_file(samples / "correct" / file); };
  // The sample: its README and the one file it changes.
  REQUIRE(fs::exists(sample / "rasterize_triangle.cpp"));
  REQUIRE_FALSE(fs::exists(sample / "inside_triangle.cpp"));
  REQUIRE_FALSE(fs::exists(sample / "rasterize_triangle_msaa.cpp"));
  const std::string changed = grader::read_file(sample / "rasterize_triangle.cpp");
  REQUIRE(changed != correct("rasterize_triangle.cpp"));
  const auto not_overlaid = [](const staged_submission& s) {
    for (const std::string& note : s.notes) CHECK(note.find("overlaid") == std::string::npos);
  };
  {
    intake_run run;
    const staged_submission s = run(sample);
    CHECK(grader::read_file(run.staging / "rasterize_triangle.cpp") == changed);
    CHECK(grader::read_file(run.staging / "inside_triangle.cpp") == correct("inside_triangle.cpp"));
    CHECK(grader::read_file(run.staging / "rasterize_triangle_msaa.cpp") == correct("rasterize_triangle_msaa.cpp"));
    CHECK(s.missing_files.empty());
    CHECK(s.unknown_files == std::vector<std::string>{"README.md"});
    REQUIRE_FALSE(s.notes.empty());
    CHECK(s.notes[0] == "overlaid on grader/samples/a2/correct");
  }
  {
    // The same path spelled another way is the same folder.
    intake_run run;
    const staged_submission s = run(samples / ".." / "a2" / "half_pixel_off" / "");
    REQUIRE_FALSE(s.notes.empty());
    CHECK(s.notes[0] == "overlaid on grader/samples/a2/correct");
  }
  {
    // A copy outside grader/samples/: the stubs for what it lacks.
    intake_run run;
    const fs::path copy = run.dir.path() / "half_pixel_off";
    fs::copy(sample, copy, fs::copy_options::recursive);
    const staged_submission s = run(copy);
    CHECK(grader::read_file(run.staging / "rasterize_triangle.cpp") == changed);
    CHECK(grader::read_file(run.staging / "inside_triangle.cpp") == stub("inside_triangle.cpp"));
    CHECK(s.missing_files == std::vector<std::string>{"inside_triangle.cpp", "rasterize_triangle_msaa.cpp"});
    not_overlaid(s);
  }
  {
    // correct/ itself is no overlay, nor a sample graded as another assignment.
    intake_run run;
    const staged_submission s = run(samples / "correct");
    CHECK(s.missing_files.empty());
    not_overlaid(s);
    intake_run other;
    const staged_submission as_a1 = grader::intake(sample, kit(), kit().assignment("a1"), other.staging, other.scratch,
                                                   grader::sandbox::instance());
    CHECK(as_a1.missing_files.size() == kit().assignment("a1").tasks.size());
    not_overlaid(as_a1);
  }
}
