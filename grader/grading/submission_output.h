#pragma once

// Grading one submission into its results folder: images/, report.html, then results.json, the
// last and the mark of a finished submission. Every file appears whole (atomic_file.h); images
// are written to a temporary folder and renamed into place.

#include <filesystem>
#include <string>

#include "grade.h"
#include "results/results_file.h"

namespace grader {

grading_result grade_into(const grading_context& context, const std::filesystem::path& submission,
                          const std::string& label, const std::filesystem::path& out_dir,
                          const std::filesystem::path& work_base, int jobs,
                          results_format format = results_format::gradescope);

// Leftovers of a killed run in a results folder: temporary files and image folders.
void remove_leftovers(const std::filesystem::path& out_dir);

}  // namespace grader
