#pragma once

// The GAMES101 skeleton's own layout (docs/instructors/course_layout.md): a submission holding the
// course's main.cpp, rasterizer.cpp/.hpp and Triangle.cpp/.hpp, with the tasks' free functions in
// main.cpp, recognised by those files and the functions main.cpp defines. Each task of the kit's
// layout that the course's files hold is read from them (course_build.h) and graded by the kit's
// tests as if its task file had been submitted; the others are said not to be graded, and why.
// So far A1 only, and not in the student kit (whose grader has no reference to read the
// functions' names from).

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/manifest.h"
#include "intake.h"

namespace grader {

// grader grade --layout: what the submission is read as.
enum class layout_choice { automatic, kit, course };
// "course", "kit" or "auto"; throws std::invalid_argument for anything else.
layout_choice parse_layout_choice(const std::string& text);

// A task file of the kit's layout, as the course's files hold it.
struct course_task {
  std::string task_file;  // the kit's: "model_matrix.cpp"
  std::string source;     // the course's file that holds it: "main.cpp"
  std::string name;       // the function's name: "get_model_matrix"
  std::string function;   // as the course declares it, for the feedback
};

struct course_tasks {
  std::vector<course_task> graded;
  std::map<std::string, std::string> not_graded;  // task file -> why, for the feedback
};

// The assignment's tasks in the course layout (none graded when it is not read in it yet).
const course_tasks& course_tasks_of(const std::string& assignment);

// Whether this grader reads `assignment` in the course layout.
bool course_layout_supported(const manifest& kit, const std::string& assignment);

struct course_recognition {
  bool found = false;                   // the course's files, side by side, and a function of the assignment
  std::filesystem::path folder;         // where they are, relative to the submission's root
  std::vector<std::string> files;       // those found there
  std::vector<std::string> functions;   // the assignment's course functions main.cpp defines
  std::vector<std::string> kit_files;   // the kit's task files the submission holds
};

course_recognition recognise_course_layout(const submission_files& opened, const assignment_info& assignment);

// Read in the course layout: when forced, or when recognised (and holding none of the kit's task
// files) for an assignment this grader reads in it.
bool read_as_course(layout_choice choice, const course_recognition& found, const manifest& kit,
                    const assignment_info& assignment);

// The course's sources and headers (the files of the recognised folder) into `staging`; every
// other file is listed as unknown. staged.course_layout is set; staged.layout_line says what was
// recognised, for the first line of the feedback.
staged_submission stage_course_files(const submission_files& opened, const course_recognition& found,
                                     const assignment_info& assignment, const std::filesystem::path& staging,
                                     const intake_limits& limits = {});

}  // namespace grader
