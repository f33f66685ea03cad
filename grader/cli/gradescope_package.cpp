#include "gradescope_package.h"

#include <unistd.h>

#include <stdexcept>

#include "atomic_file.h"
#include "export_kit.h"
#include "grade.h"
#include "process.h"
#include "temp_dir.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

const char* const zip_tool = "/usr/bin/zip";
// The scripts at the zip's top (Gradescope runs setup.sh and run_autograder from there).
const char* const scripts[] = {"setup.sh", "run_autograder"};

}  // namespace

gradescope_package package_gradescope(const manifest& kit, const std::string& assignment, const fs::path& zip) {
  if (!kit.has_reference)
    throw std::invalid_argument("package runs in the instructor's repository (this build has no reference/)");
  kit.assignment(assignment);  // a usage error when unknown
  if (::access(zip_tool, X_OK) != 0)
    throw std::runtime_error(std::string(zip_tool) + " is not installed (Debian package zip)");

  temp_dir staging("gradescope-package-");
  fs::permissions(staging.path(), fs::perms::owner_all);  // it holds the hidden tests
  const fs::path top = staging.path() / "autograder";
  const fs::path sources = top / "kit";
  std::size_t files = 0;
  const auto take = [&](const fs::path& from, const fs::path& to) {
    copy_into(from, to);
    ++files;
  };
  for (const std::string& file : build_source_files(kit.root)) take(kit.root / file, sources / file);
  // reference/ whole (the build configures every assignment's reference programs) and the scene
  // files, which test files may name.
  for (const char* tree : {"reference", "scenes"}) {
    for (const std::string& file : tree_files(kit.root, tree)) take(kit.root / file, sources / file);
  }
  // The assignment's tests, hidden ones included: exactly the files the grader loads.
  for (const test_spec& t : load_assignment_tests(kit, assignment, {})) {
    take(t.file, sources / fs::relative(t.file, kit.root));
  }
  for (const char* script : scripts) {
    take(kit.root / "grader" / "gradescope" / script, top / script);
    fs::permissions(top / script, fs::perms(0755));
  }
  write_file_atomic(top / "assignment", assignment + "\n");
  ++files;

  // zip adds to an archive that exists: write a new one beside the target, then rename it.
  const fs::path target = fs::absolute(zip);
  const fs::path partial = target.string() + ".partial";
  std::error_code ignored;
  fs::remove(partial, ignored);
  process_spec spec;
  spec.argv = {zip_tool, "-q", "-r", "-X", partial.string(), "."};
  spec.env = {"PATH=/usr/bin:/bin", "LC_ALL=C"};
  spec.cwd = top.string();
  const process_result r = run_process(spec);
  if (!r.started || !r.exited || r.exit_code != 0 || !fs::exists(partial)) {
    fs::remove(partial, ignored);
    throw std::runtime_error("zip failed writing " + target.string() + ": " +
                             (r.started ? r.err + r.out : r.start_error));
  }
  fs::rename(partial, target);
  gradescope_package result;
  result.zip = target;
  result.files = files;
  result.zip_bytes = fs::file_size(target);
  return result;
}

}  // namespace grader
