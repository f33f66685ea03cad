#pragma once

// Compiling task files and linking drivers like the kit's CMake does (same compiler, flags and
// libraries, from the manifest). A student's file is compiled inside the sandbox, seeing only
// the staged submission (/src), a copy of the kit's headers (/kit) and /usr; the link runs in the
// sandbox too, on the objects it is handed. Reference and driver sources are trusted and are
// compiled directly.

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "common/manifest.h"
#include "precompiled_header.h"
#include "sandbox/sandbox.h"

namespace grader {

struct toolchain {
  std::string compiler;            // the real path of the manifest's compiler (under /usr)
  std::vector<std::string> flags;  // the kit's flags plus diagnostics settings
  std::vector<std::string> link_options;
  std::vector<std::string> libraries;
  std::filesystem::path framework_archive;
  bool sanitize = false;  // a sanitizer build: no address-space limit (the sanitizers reserve terabytes)
};
toolchain make_toolchain(const manifest& kit);

// The headers a task file may include, copied into the reference cache: kit/<a>/*.h for the
// assignment and its upstream ones, kit/framework/*.h, and the precompiled headers kit/pch/.
struct kit_headers {
  std::filesystem::path dir;
  std::vector<std::string> include_subdirs;  // in search order: "a2", "a1", "framework"
  std::vector<precompiled_header> pchs;      // the common one first; none when it could not be built
};

struct build_step {
  bool ok = false;
  std::string log;  // the compiler's or linker's messages, trimmed
  double wall_s = 0;
};

// /src/<file> -> <object_dir>/<file>.o, with `extra_flags` after the kit's. Rejects an object
// whose dependencies include anything outside /src, /kit and /usr (a second line of defence when
// bubblewrap is not available).
build_step compile_student(const toolchain& tools, const kit_headers& headers, const std::filesystem::path& staging,
                           const std::string& file, const std::filesystem::path& object_dir, const sandbox& box,
                           const std::vector<std::string>& extra_flags = {});

// A trusted source (reference, driver) with the kit's headers plus extra include folders, and
// flags after the kit's.
build_step compile_trusted(const toolchain& tools, const kit_headers& headers, const std::filesystem::path& source,
                           const std::vector<std::filesystem::path>& extra_includes,
                           const std::filesystem::path& object, const std::vector<std::string>& extra_flags = {});

// The precompiled header of kit_headers (trusted).
build_step compile_pch(const toolchain& tools, const kit_headers& headers, const std::filesystem::path& header);

// Every header `source` reads, as the compiler lists them (trusted; empty when it fails).
std::set<std::string> headers_read(const toolchain& tools, const kit_headers& headers,
                                   const std::filesystem::path& source);

// objects + the framework archive + its libraries -> output, in the sandbox; stripped of its symbol table.
build_step link_program(const toolchain& tools, const std::vector<std::filesystem::path>& objects,
                        const std::filesystem::path& output, const sandbox& box);

// At most max_lines lines and max_bytes bytes, saying how much was cut.
std::string trim_log(const std::string& log, std::size_t max_lines = 40, std::size_t max_bytes = 6000);

}  // namespace grader
