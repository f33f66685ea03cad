#pragma once

// report.html: one self-contained page (styles inline, images embedded as data: URIs) that a
// student can open anywhere: the total, what was graded, the build messages, and per test the
// score, the feedback and the image triple yours / expected / difference. Hidden tests show their
// name and score only (their feedback would show their input).

#include <filesystem>
#include <string>

#include "grading_result.h"
#include "common/manifest.h"

namespace grader {

std::string report_html(const grading_result& result, const assignment_info& assignment);

// Writes <out>/report.html atomically.
void write_report(const std::filesystem::path& out, const grading_result& result, const assignment_info& assignment);

std::string html_escape(const std::string& text);
std::string base64(const std::string& bytes);

}  // namespace grader
