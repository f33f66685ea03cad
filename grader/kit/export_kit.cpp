#include "export_kit.h"

#include <set>
#include <stdexcept>

#include "common/atomic_file.h"
#include "sandbox/driver_run.h"
#include "evaluation/data/gzip_file.h"
#include "grading/grade.h"
#include "grading/reference_cache.h"
#include "common/temp_dir.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

// The kit's workflow (contents.json, "kit_workflow") names the assignments with public tests so.
constexpr const char* kit_workflow_placeholder = "KIT_ASSIGNMENTS";

void list_files(const kit_contents& contents, const fs::path& root, const std::vector<std::string>& names,
                const std::vector<std::string>& trees, std::vector<std::string>& files) {
  for (const std::string& file : names) {
    if (fs::exists(root / file)) files.push_back(file);
  }
  for (const std::string& tree : trees) {
    const std::vector<std::string> in_tree = tree_files(contents, root, tree);
    files.insert(files.end(), in_tree.begin(), in_tree.end());
  }
}

// The reference's outputs `from` into grader/expected/<a>/<id>/<key>/; their hashes are public.
// The float buffers (color.f32, ...) go gzip-compressed (the grader reads either, outputs.h):
// raw they were 62.8 of the kit's 66.5 MB, mostly background, and compress some 550-fold.
// output.json stays as it is.
void ship_outputs(const fs::path& from, const fs::path& to, std::set<std::string>& shipped) {
  make_folder(to);
  for (const auto& entry : fs::directory_iterator(from)) {
    if (!entry.is_regular_file()) continue;
    const fs::path target = to / entry.path().filename();
    if (entry.path().extension() == ".f32") {
      write_gzip_copy(entry.path(), gzip_name(target));
    } else {
      copy_into(entry.path(), target);
    }
    shipped.insert(file_content_hash(entry.path()));
  }
}

}  // namespace

std::vector<std::string> tree_files(const kit_contents& contents, const fs::path& root, const std::string& tree) {
  std::vector<std::string> files;
  for (auto it = fs::recursive_directory_iterator(root / tree); it != fs::recursive_directory_iterator(); ++it) {
    const std::string relative = fs::relative(it->path(), root).generic_string();
    if (it->path().filename().string().rfind(".", 0) == 0 || is_left_out(contents, relative)) {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (!it->is_symlink() && it->is_regular_file()) files.push_back(relative);
  }
  return files;
}

void copy_into(const fs::path& from, const fs::path& to) {
  make_folder(to.parent_path());
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

std::vector<std::string> build_source_files(const kit_contents& contents, const fs::path& root) {
  std::vector<std::string> files;
  list_files(contents, root, contents.build_files, contents.build_trees, files);
  return files;
}

kit_export export_kit(const manifest& kit, const fs::path& dir, int jobs, const sandbox& box, std::ostream* log) {
  if (!kit.has_reference)
    throw std::invalid_argument("export-kit runs in the instructor's repository (this build has no reference/)");
  std::error_code error;
  if (fs::exists(dir, error) && !fs::is_empty(dir, error))
    throw std::invalid_argument("export-kit: " + dir.string() + " is not empty");
  const kit_contents contents = load_kit_contents(kit_contents_file(kit.root));
  kit_export result;
  result.dir = dir;
  make_folder(dir);

  std::vector<std::string> files = build_source_files(contents, kit.root);
  list_files(contents, kit.root, contents.kit_files, contents.kit_trees, files);
  for (const std::string& file : files) copy_into(kit.root / file, dir / file);
  copy_into(kit.root / contents.kit_readme, dir / "README.md");

  // The public tests with the reference's outputs for them and their mistake models; what the
  // hidden ones are, for the scan.
  std::set<std::string> shipped;
  for (const auto& [name, a] : kit.assignments) {
    if (load_assignment_tests(kit, name, {}).empty()) {
      if (log) *log << "grader: " << name << " has no tests (" << kit.tests_dir(name).string() << "): none exported\n";
      continue;
    }
    const grading_context context = prepare_grading(kit, name, {}, jobs, box, log);
    for (const prepared_test& t : context.tests) {
      std::vector<fs::path> outputs;
      if (!t.build) outputs.push_back(t.expected);
      for (const fs::path& out : t.mistake_outs) {
        if (!out.empty()) outputs.push_back(out);
      }
      if (t.spec.visibility != visibility::visible) {
        add_hidden_test(result.secrets, t.spec.id, t.spec.file, outputs);
        continue;
      }
      ++result.public_tests[name];
      copy_into(t.spec.file, dir / "grader" / "tests" / name / t.spec.file.filename());
      shipped.insert(file_content_hash(t.spec.file));
      if (t.build) continue;
      const fs::path expected = dir / "grader" / "expected" / name / t.spec.id;
      ship_outputs(t.expected, expected / run_key(driver_input(t.spec.input, t.spec.id)), shipped);
      for (size_t m = 0; m < t.mistakes.size(); ++m) {
        if (t.mistake_outs[m].empty()) continue;
        ship_outputs(t.mistake_outs[m], expected / run_key(driver_input(t.mistakes[m].input, t.spec.id)), shipped);
      }
    }
  }
  std::string assignments;
  for (const auto& [name, count] : result.public_tests) assignments += (assignments.empty() ? "" : ", ") + name;
  std::string workflow = read_file(kit.root / contents.kit_workflow);
  const size_t at = workflow.find(kit_workflow_placeholder);
  if (at == std::string::npos) throw std::runtime_error(contents.kit_workflow + ": no " + kit_workflow_placeholder);
  workflow.replace(at, std::string(kit_workflow_placeholder).size(), assignments);
  make_folder(dir / kit_workflow_path);
  write_file_atomic(dir / kit_workflow_path / "selftest.yml", workflow);

  // A hidden test's output that is byte for byte a public one's is public.
  for (const std::string& hash : shipped) result.secrets.hidden_contents.erase(hash);
  add_reference_bodies(result.secrets, kit);

  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    ++result.files;
    result.bytes += entry.file_size();
  }
  result.leaks = scan_kit(dir, result.secrets);
  return result;
}

}  // namespace grader
