#include "gradescope_package.h"

#include <unistd.h>

#include <stdexcept>

#include "common/atomic_file.h"
#include "export_kit.h"
#include "grading/grade.h"
#include "sandbox/process.h"
#include "common/temp_dir.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

const char* const zip_tool = "/usr/bin/zip";
// The scripts at the zip's top (Gradescope runs setup.sh and run_autograder from there).
const char* const scripts[] = {"setup.sh", "run_autograder"};

// Whether the package takes `file` (relative to the repository): of assignments/ and reference/,
// only the folders of `assignments` (the build configures the assignments it finds).
bool for_these(const std::string& file, const std::vector<std::string>& assignments) {
  for (const char* tree : {"assignments/", "reference/"}) {
    if (file.rfind(tree, 0) != 0) continue;
    for (const std::string& a : assignments) {
      if (file.rfind(tree + a + "/", 0) == 0) return true;
    }
    return false;
  }
  return true;
}

}  // namespace

gradescope_package package_gradescope(const manifest& kit, const std::string& assignment, const fs::path& zip) {
  if (!kit.has_reference)
    throw std::invalid_argument("package runs in the instructor's repository (this build has no reference/)");
  kit.assignment(assignment);  // a usage error when unknown
  if (::access(zip_tool, X_OK) != 0)
    throw std::runtime_error(std::string(zip_tool) + " is not installed (Debian package zip)");
  const kit_contents contents = load_kit_contents(kit_contents_file(kit.root));

  temp_dir staging("gradescope-package-");
  fs::permissions(staging.path(), fs::perms::owner_all);  // it holds the hidden tests
  const fs::path top = staging.path() / "autograder";
  const fs::path sources = top / "kit";
  std::size_t files = 0;
  const auto take = [&](const fs::path& from, const fs::path& to) {
    copy_into(from, to);
    ++files;
  };
  // The build's sources with the stubs and the reference of this assignment and of those upstream
  // of it, and the scene files, which test files may name.
  const std::vector<std::string> assignments = kit.with_upstream(assignment);
  std::vector<std::string> wanted = build_source_files(contents, kit.root);
  for (const char* tree : {"reference", "scenes"}) {
    const std::vector<std::string> in_tree = tree_files(contents, kit.root, tree);
    wanted.insert(wanted.end(), in_tree.begin(), in_tree.end());
  }
  for (const std::string& file : wanted) {
    if (for_these(file, assignments)) take(kit.root / file, sources / file);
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
