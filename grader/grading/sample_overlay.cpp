#include "sample_overlay.h"

#include <sys/stat.h>

#include <iostream>
#include <set>
#include <stdexcept>

namespace grader {
namespace fs = std::filesystem;

fs::path sample_base(const fs::path& submission, const manifest& kit, const assignment_info& assignment) {
  std::error_code error;
  const fs::path samples = fs::canonical(kit.root / "grader" / "samples" / assignment.name, error);
  if (error) return {};
  const fs::path folder = fs::canonical(submission, error);
  if (error || !fs::is_directory(folder) || folder.parent_path() != samples) return {};
  const fs::path base = samples / "correct";
  if (folder == base || !fs::is_directory(base)) return {};
  return base;
}

fs::path overlay_sample(const fs::path& submission, const manifest& kit, const assignment_info& assignment,
                        const fs::path& overlaid, std::vector<std::string>& notes) {
  const fs::path base = sample_base(submission, kit, assignment);
  if (base.empty()) return submission;
  std::set<std::string> in_sample;  // file names anywhere in the sample
  for (const auto& entry : fs::recursive_directory_iterator(submission))
    if (!entry.is_directory()) in_sample.insert(entry.path().filename().string());
  fs::create_directories(overlaid);
  ::chmod(overlaid.c_str(), 0755);
  for (const task_file& task : assignment.tasks) {
    if (in_sample.count(task.file) || !fs::is_regular_file(base / task.file)) continue;
    fs::copy_file(base / task.file, overlaid / task.file);
  }
  fs::copy(submission, overlaid, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
  const std::string note = "overlaid on " + fs::relative(base, fs::canonical(kit.root)).string();
  std::cerr << "grader: " << fs::relative(fs::canonical(submission), fs::canonical(kit.root)).string() << " "
            << note << "\n";
  notes.insert(notes.begin(), note);
  return overlaid;
}

}  // namespace grader
