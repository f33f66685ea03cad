#pragma once

// What a student kit (grader export-kit) must not hold, and the scan that proves it holds none of
// it: the reference's function bodies (those that differ from the stub's), the ids of the hidden
// tests, the hidden test files, and the reference's outputs for the hidden tests, raw or inside a
// gzip file (the kit ships its large expected outputs compressed).

#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/manifest.h"

namespace grader {

struct kit_secrets {
  std::map<std::string, std::string> bodies;           // normalised body -> "reference/a2/x.cpp: insideTriangle"
  std::set<std::string> hidden_ids;                    // the hidden tests' ids
  std::set<std::string> hidden_file_names;             // their file names
  std::map<std::string, std::string> hidden_contents;  // content hash -> what it is (test file, expected output)
  std::uintmax_t largest_hidden = 0;                   // bytes: a gzip file is inflated up to this
};

struct kit_leak {
  std::filesystem::path file;  // relative to the kit
  std::string what;
};

// C++ source without its comments (string and character literals kept), every run of whitespace
// removed: the form in which bodies are compared.
std::string normalised_code(const std::string& source);

// The bodies ("{...}", normalised) of the functions a source defines, at namespace or class scope.
std::vector<std::string> function_bodies(const std::string& source);

// Every function body of reference/<a>/* that is not also a body of the stub of the same name.
void add_reference_bodies(kit_secrets& secrets, const manifest& kit);

// A hidden test: its id, its file, and the files of the reference's outputs for it.
void add_hidden_test(kit_secrets& secrets, const std::string& id, const std::filesystem::path& test_file,
                     const std::vector<std::filesystem::path>& output_dirs);

// Content hash of a file, as hidden_contents keys it.
std::string file_content_hash(const std::filesystem::path& file);

// Everything secret found under `kit_dir`, one entry per file and kind of secret. A gzip file (by
// its first bytes) is checked by what it inflates to as well, and one that does not inflate is a leak.
std::vector<kit_leak> scan_kit(const std::filesystem::path& kit_dir, const kit_secrets& secrets);

}  // namespace grader
