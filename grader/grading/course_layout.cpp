#include "course_layout.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <stdexcept>

namespace grader {
namespace fs = std::filesystem;

namespace {

// The files that make a folder the course's (A1 and A2; A3 adds Shader.hpp and Texture.*).
const std::vector<std::string> course_files = {"main.cpp", "rasterizer.cpp", "rasterizer.hpp", "Triangle.cpp",
                                               "Triangle.hpp"};

// What a course folder may hold that its sources read: staged with them.
bool is_source_or_header(const fs::path& file) {
  static const std::set<std::string> extensions = {".cpp", ".cc", ".cxx", ".hpp", ".h", ".hh", ".hxx", ".inl"};
  return extensions.count(file.extension().string()) > 0;
}

// Its first `max_bytes` (a larger main.cpp is refused at staging anyway).
std::string text_of(const fs::path& file, std::size_t max_bytes) {
  std::ifstream in(file, std::ios::binary);
  std::string text(max_bytes, '\0');
  in.read(text.data(), std::streamsize(max_bytes));
  text.resize(std::size_t(in.gcount()));
  return text;
}

// Whether `source` defines a function `name` returning a matrix (Matrix4f, Eigen::Matrix4f): a
// definition, not a call (main() calls them).
bool defines_matrix_function(const std::string& source, const std::string& name) {
  const std::regex definition("Matrix4f\\s+" + name + "\\s*\\(");
  return std::regex_search(source, definition);
}

std::string joined(const std::vector<std::string>& items, const std::string& separator = ", ") {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : separator) + item;
  return text;
}

}  // namespace

layout_choice parse_layout_choice(const std::string& text) {
  if (text == "course") return layout_choice::course;
  if (text == "kit") return layout_choice::kit;
  if (text == "auto") return layout_choice::automatic;
  throw std::invalid_argument("--layout takes course, kit or auto, not " + text);
}

const course_tasks& course_tasks_of(const std::string& assignment) {
  static const std::map<std::string, course_tasks> tasks = {
      {"a1",
       {{{"model_matrix.cpp", "main.cpp", "get_model_matrix", "Eigen::Matrix4f get_model_matrix(float rotation_angle)"},
         {"projection_matrix.cpp", "main.cpp", "get_projection_matrix",
          "Eigen::Matrix4f get_projection_matrix(float eye_fov, float aspect_ratio, float zNear, float zFar)"},
         {"rotation.cpp", "main.cpp", "get_rotation", "Eigen::Matrix4f get_rotation(Eigen::Vector3f axis, float angle)"}},
        {{"view_matrix.cpp",
          "A1T4, the kit's optional view matrix (get_view_matrix(eye, gaze, up), a look-at), has no counterpart in "
          "the course's files: the course's get_view_matrix(eye_pos) is a translation only, given with the "
          "skeleton. Its tests are not graded in the course layout."}}}},
  };
  static const course_tasks none;
  const auto found = tasks.find(assignment);
  return found == tasks.end() ? none : found->second;
}

bool course_layout_supported(const manifest& kit, const std::string& assignment) {
  return kit.has_reference && !course_tasks_of(assignment).graded.empty();
}

course_recognition recognise_course_layout(const submission_files& opened, const assignment_info& assignment) {
  course_recognition found;
  std::set<std::string> task_files;
  for (const task_file& task : assignment.tasks) task_files.insert(task.file);
  std::map<fs::path, std::set<std::string>> by_folder;  // folder -> the course's files in it
  std::vector<fs::path> folders;                        // in the walk's order: the shallowest first
  for (const submission_file& f : opened.files) {
    if (is_noise(f.relative) || !fs::is_regular_file(f.status)) continue;
    const std::string name = f.relative.filename().string();
    if (task_files.count(name)) found.kit_files.push_back(f.relative.string());
    if (std::find(course_files.begin(), course_files.end(), name) == course_files.end()) continue;
    const fs::path folder = f.relative.parent_path();
    if (!by_folder.count(folder)) folders.push_back(folder);
    by_folder[folder].insert(name);
  }
  // The kit's own A1 has a main.cpp too: the folder must hold main.cpp and all but one of the
  // others (a student may leave out a file they did not touch).
  for (const fs::path& folder : folders) {
    const std::set<std::string>& names = by_folder[folder];
    if (!names.count("main.cpp") || names.size() < course_files.size() - 1) continue;
    found.folder = folder;
    for (const std::string& name : course_files)
      if (names.count(name)) found.files.push_back(name);
    const std::string main_text = text_of(opened.root / folder / "main.cpp", intake_limits{}.task_file_bytes);
    for (const course_task& task : course_tasks_of(assignment.name).graded) {
      if (defines_matrix_function(main_text, task.name)) found.functions.push_back(task.name);
    }
    found.found = !found.functions.empty();
    break;
  }
  return found;
}

bool read_as_course(layout_choice choice, const course_recognition& found, const manifest& kit,
                    const assignment_info& assignment) {
  if (choice != layout_choice::automatic) return choice == layout_choice::course;
  return found.found && found.kit_files.empty() && course_layout_supported(kit, assignment.name);
}

staged_submission stage_course_files(const submission_files& opened, const course_recognition& found,
                                     const assignment_info& assignment, const fs::path& staging,
                                     const intake_limits& limits) {
  staged_submission staged;
  staged.dir = staging;
  staged.notes = opened.notes;
  staged.course_layout = true;
  std::vector<bool> used(opened.files.size(), false);
  for (size_t i = 0; i < opened.files.size(); ++i) {
    const submission_file& f = opened.files[i];
    if (found.files.empty() || f.relative.parent_path() != found.folder || !is_source_or_header(f.relative) ||
        is_noise(f.relative))
      continue;
    used[i] = true;
    const std::optional<std::string> refused = take_submission_file(opened, f, staging / f.relative.filename(), limits);
    if (refused) {
      staged.notes.push_back(*refused);
      staged.unknown_files.push_back(f.relative.string());
    }
  }
  list_unknown_files(opened, used, limits, staged);
  const std::string where = found.folder.empty() ? "" : " (in " + found.folder.string() + "/)";
  if (found.files.empty()) {
    staged.layout_line = "Course layout (the GAMES101 skeleton's files), as asked: but the submission holds no main.cpp "
                         "with rasterizer.cpp/.hpp and Triangle.cpp/.hpp beside it.";
  } else {
    std::vector<std::string> graded;
    for (const course_task& task : course_tasks_of(assignment.name).graded) graded.push_back(task.name);
    staged.layout_line = "Course layout (the GAMES101 skeleton's files): " + joined(found.files) + where +
                         "; graded from main.cpp: " + joined(graded) + ".";
  }
  return staged;
}

}  // namespace grader
