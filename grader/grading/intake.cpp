#include "intake.h"

#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "sample_overlay.h"
#include "zip_archive.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

bool is_zip(const fs::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  if (extension == ".zip") return true;
  std::ifstream in(file, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return in.gcount() == 4 && magic[0] == 'P' && magic[1] == 'K' && magic[2] == 3 && magic[3] == 4;
}

std::vector<submission_file> walk(const fs::path& root) {
  std::vector<submission_file> files;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    const fs::file_status status = it->symlink_status();
    if (fs::is_directory(status)) continue;
    files.push_back({fs::relative(it->path(), root), status});
    if (files.size() > 10000) throw submission_error("the submission holds more than 10000 files");
  }
  if (error) throw submission_error("cannot read the submission folder: " + error.message());
  std::sort(files.begin(), files.end(), [](const submission_file& a, const submission_file& b) {
    const auto depth = [](const fs::path& p) { return std::distance(p.begin(), p.end()); };
    if (depth(a.relative) != depth(b.relative)) return depth(a.relative) < depth(b.relative);
    return a.relative < b.relative;
  });
  return files;
}

void copy_regular(const fs::path& from, const fs::path& to) {
  std::error_code error;
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, error);
  if (error) throw std::runtime_error("cannot copy " + from.string() + " to " + to.string() + ": " + error.message());
  ::chmod(to.c_str(), 0644);
}

}  // namespace

bool is_noise(const fs::path& relative) {
  const std::string first = relative.begin()->string();
  const std::string name = relative.filename().string();
  return first == "__MACOSX" || name == ".DS_Store" || name == "Thumbs.db" || name.rfind("._", 0) == 0;
}

submission_files open_submission(const fs::path& submission, const manifest& kit, const assignment_info& assignment,
                                 const fs::path& scratch, const sandbox& box) {
  std::error_code error;
  const fs::file_status status = fs::status(submission, error);
  if (error || !fs::exists(status)) throw std::invalid_argument("no such submission: " + submission.string());

  submission_files opened;
  if (fs::is_directory(status)) {
    opened.root = overlay_sample(submission, kit, assignment, scratch / "overlaid", opened.notes);
    opened.files = walk(opened.root);
  } else if (fs::is_regular_file(status) && is_zip(submission)) {
    opened.root = scratch / "unzipped";
    fs::create_directories(opened.root);
    ::chmod(opened.root.c_str(), 0755);
    extract_zip(submission, opened.root, box);
    opened.files = walk(opened.root);
  } else if (fs::is_regular_file(status)) {
    opened.root = submission.parent_path();
    opened.files.push_back({submission.filename(), fs::symlink_status(submission)});
  } else {
    throw submission_error(submission.filename().string() + " is neither a folder, a .zip nor a source file");
  }
  return opened;
}

std::optional<std::string> take_submission_file(const submission_files& opened, const submission_file& f,
                                                const fs::path& target, const intake_limits& limits) {
  if (!fs::is_regular_file(f.status)) return f.relative.string() + " is a symbolic link or not a regular file; it was ignored";
  std::error_code error;
  const std::uintmax_t size = fs::file_size(opened.root / f.relative, error);
  if (error || size > limits.task_file_bytes) {
    return f.relative.string() + " is larger than " + std::to_string(limits.task_file_bytes >> 10) + " KiB; it was ignored";
  }
  copy_regular(opened.root / f.relative, target);
  return std::nullopt;
}

void list_unknown_files(const submission_files& opened, const std::vector<bool>& used, const intake_limits& limits,
                        staged_submission& staged) {
  size_t listed = 0;
  for (size_t i = 0; i < opened.files.size(); ++i) {
    if (used[i] || is_noise(opened.files[i].relative)) continue;
    if (listed++ < limits.listed_unknown) staged.unknown_files.push_back(opened.files[i].relative.string());
  }
  if (listed > limits.listed_unknown) {
    staged.unknown_files.push_back("... and " + std::to_string(listed - limits.listed_unknown) + " more");
  }
}

staged_submission stage_task_files(const submission_files& opened, const manifest& kit,
                                   const assignment_info& assignment, const fs::path& staging,
                                   const intake_limits& limits) {
  staged_submission staged;
  staged.dir = staging;
  staged.notes = opened.notes;
  const std::vector<submission_file>& files = opened.files;
  std::vector<bool> used(files.size(), false);
  for (const task_file& task : assignment.tasks) {
    std::vector<size_t> candidates;
    for (size_t i = 0; i < files.size(); ++i) {
      if (files[i].relative.filename() == task.file && !is_noise(files[i].relative)) candidates.push_back(i);
    }
    const fs::path target = staging / task.file;
    bool taken = false;
    for (size_t i : candidates) {
      const submission_file& f = files[i];
      used[i] = true;
      if (taken) {
        staged.notes.push_back(f.relative.string() + ": another copy of " + task.file + " was used (" + task.file +
                               " nearest the top of the submission); this one was ignored");
        staged.unknown_files.push_back(f.relative.string());
        continue;
      }
      const std::optional<std::string> refused = take_submission_file(opened, f, target, limits);
      if (refused) {
        staged.notes.push_back(*refused);
        staged.unknown_files.push_back(f.relative.string());
        continue;
      }
      taken = true;
    }
    if (!taken) {
      copy_regular(kit.stub(assignment.name, task.file), target);
      staged.missing_files.push_back(task.file);
    }
    staged.from_submission[task.file] = taken;
  }
  list_unknown_files(opened, used, limits, staged);
  return staged;
}

staged_submission intake(const fs::path& submission, const manifest& kit, const assignment_info& assignment,
                         const fs::path& staging, const fs::path& scratch, const sandbox& box,
                         const intake_limits& limits) {
  return stage_task_files(open_submission(submission, kit, assignment, scratch, box), kit, assignment, staging, limits);
}

}  // namespace grader
