#include "compile.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"
#include "sandbox/process.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

process_limits compiler_limits(bool sanitize) {
  process_limits limits;
  limits.wall_s = 120;
  limits.cpu_s = 90;
  limits.address_space = sanitize ? 0 : 4ull << 30;
  limits.file_size = 512ull << 20;
  limits.processes = 16;
  limits.memory = 4ull << 30;
  return limits;
}

std::string combined_output(const sandbox_outcome& o) {
  std::string text = o.err;
  if (!o.out.empty()) text = o.out + (text.empty() ? "" : "\n" + text);
  return text;
}

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  if (from.empty()) return;
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
}

// The files a make-style dependency file lists (after "target:"), unescaped.
std::vector<std::string> dependencies(const std::string& text) {
  std::vector<std::string> files;
  const size_t colon = text.find(": ");
  std::string current;
  for (size_t i = colon == std::string::npos ? 0 : colon + 1; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\\' && i + 1 < text.size() && text[i + 1] == '\n') {
      ++i;
    } else if (c == '\\' && i + 1 < text.size() && text[i + 1] == ' ') {
      current += ' ';
      ++i;
    } else if (c == ' ' || c == '\n' || c == '\t') {
      if (!current.empty()) files.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) files.push_back(current);
  return files;
}

std::vector<std::string> include_flags(const kit_headers& headers, const std::string& kit_visible,
                                       const std::string& pch = "") {
  std::vector<std::string> flags;
  for (const std::string& sub : headers.include_subdirs) flags.push_back("-I" + kit_visible + "/" + sub);
  if (!pch.empty()) flags.insert(flags.end(), {"-include", kit_visible + "/" + pch, "-Winvalid-pch"});
  return flags;
}

// A trusted compiler run: status 0 means it worked.
build_step run_trusted(const toolchain& tools, const std::vector<std::string>& args, std::string* out = nullptr) {
  process_spec spec;
  spec.argv = {tools.compiler};
  spec.argv.insert(spec.argv.end(), tools.flags.begin(), tools.flags.end());
  spec.argv.insert(spec.argv.end(), args.begin(), args.end());
  spec.env = {"PATH=/usr/bin:/bin", "LC_ALL=C"};
  spec.limits = compiler_limits(true);
  spec.limits.capture_bytes = 1 << 20;
  const process_result r = run_process(spec);
  build_step step;
  step.wall_s = r.wall_s;
  step.ok = r.started && r.exited && r.exit_code == 0;
  step.log = trim_log(r.started ? r.err + (out ? "" : r.out) : r.start_error, 80, 12000);
  if (r.wall_timeout) step.log += "(stopped after " + std::to_string(int(spec.limits.wall_s)) + " s of wall-clock time)\n";
  if (out) *out = r.out;
  return step;
}

}  // namespace

toolchain make_toolchain(const manifest& kit) {
  toolchain tools;
  std::error_code error;
  const fs::path compiler = fs::canonical(kit.compiler, error);
  if (error) throw std::runtime_error("the compiler " + kit.compiler.string() + " was not found");
  if (compiler.string().rfind("/usr/", 0) != 0) {
    throw std::runtime_error("the compiler " + compiler.string() + " is not under /usr, where the sandbox sees it");
  }
  tools.compiler = compiler.string();
  tools.flags = kit.compile_flags;
  tools.flags.insert(tools.flags.end(), {"-fdiagnostics-color=never", "-fmax-errors=20"});
  for (const fs::path& dir : kit.system_include_dirs) tools.flags.insert(tools.flags.end(), {"-isystem", dir.string()});
  tools.link_options = kit.link_options;
  // gold links a driver about three times faster than the default linker (bfd).
  if (::access("/usr/bin/ld.gold", X_OK) == 0) tools.link_options.push_back("-fuse-ld=gold");
  tools.libraries = kit.libraries;
  tools.framework_archive = kit.framework_archive;
  tools.sanitize = kit.sanitize;
  return tools;
}

build_step compile_student(const toolchain& tools, const kit_headers& headers, const fs::path& staging,
                           const std::string& file, const fs::path& object_dir, const sandbox& box,
                           const std::vector<std::string>& extra_flags) {
  const sandbox_mount src{staging, "/src", false};
  const sandbox_mount kit{headers.dir, "/kit", false};
  const sandbox_mount obj{object_dir, "/obj", true};
  const std::string object = box.visible(obj) + "/" + file + ".o";
  const std::string deps = box.visible(obj) + "/" + file + ".d";
  sandbox_request request;
  request.argv = {tools.compiler};
  request.argv.insert(request.argv.end(), tools.flags.begin(), tools.flags.end());
  request.argv.insert(request.argv.end(), extra_flags.begin(), extra_flags.end());
  const std::vector<std::string> includes =
      include_flags(headers, box.visible(kit), pch_for(headers.pchs, staging / file));
  request.argv.insert(request.argv.end(), includes.begin(), includes.end());
  request.argv.insert(request.argv.end(), {"-MD", "-MF", deps, "-c", box.visible(src) + "/" + file, "-o", object});
  request.mounts = {src, kit, obj};
  request.cwd = obj.inside;
  request.limits = compiler_limits(tools.sanitize);
  const sandbox_outcome outcome = box.run(request);
  build_step step;
  step.wall_s = outcome.wall_s;
  std::string log = combined_output(outcome);
  // Paths as the student knows them, whichever mode ran.
  replace_all(log, box.visible(src) + "/", "");
  replace_all(log, box.visible(kit) + "/", "");
  if (outcome.what == sandbox_outcome::kind::not_started) {
    throw std::runtime_error("the compiler " + outcome.describe());
  }
  if (!outcome.ok()) {
    step.log = trim_log(log);
    if (outcome.what != sandbox_outcome::kind::exit_status) step.log += "\nThe compiler " + outcome.sentence();
    return step;
  }
  // Every file the compiler read must be the submission's, the kit's or the system's.
  std::ifstream in(object_dir / (file + ".d"));
  std::stringstream text;
  text << in.rdbuf();
  for (const std::string& dependency : dependencies(text.str())) {
    const bool allowed = dependency.rfind(box.visible(src) + "/", 0) == 0 ||
                         dependency.rfind(box.visible(kit) + "/", 0) == 0 || dependency.rfind("/usr/", 0) == 0;
    if (!allowed) {
      step.log = file + " includes " + dependency +
                 ", which is outside the files a submission may use (its own task files, the kit's headers "
                 "and the system's); it was not accepted.";
      std::error_code ignored;
      fs::remove(object_dir / (file + ".o"), ignored);
      return step;
    }
  }
  step.ok = fs::exists(object_dir / (file + ".o"));
  step.log = trim_log(log);
  if (!step.ok) step.log += "\nThe compiler produced no object file.";
  return step;
}

build_step compile_trusted(const toolchain& tools, const kit_headers& headers, const fs::path& source,
                           const std::vector<fs::path>& extra_includes, const fs::path& object,
                           const std::vector<std::string>& extra_flags) {
  std::vector<std::string> args = extra_flags;
  for (const fs::path& dir : extra_includes) args.push_back("-I" + dir.string());
  const std::vector<std::string> includes =
      include_flags(headers, headers.dir.string(), pch_for(headers.pchs, source));
  args.insert(args.end(), includes.begin(), includes.end());
  args.insert(args.end(), {"-c", source.string(), "-o", object.string()});
  return run_trusted(tools, args);
}

build_step compile_pch(const toolchain& tools, const kit_headers& headers, const fs::path& header) {
  std::vector<std::string> args = include_flags(headers, headers.dir.string());
  args.insert(args.end(), {"-x", "c++-header", header.string(), "-o", header.string() + ".gch"});
  return run_trusted(tools, args);
}

std::set<std::string> headers_read(const toolchain& tools, const kit_headers& headers, const fs::path& source) {
  std::vector<std::string> args = include_flags(headers, headers.dir.string());
  args.insert(args.end(), {"-M", source.string()});
  std::string listing;
  if (!run_trusted(tools, args, &listing).ok) return {};
  const std::vector<std::string> files = dependencies(listing);
  std::set<std::string> read(files.begin(), files.end());
  read.erase(source.string());
  return read;
}

build_step link_program(const toolchain& tools, const std::vector<fs::path>& objects, const fs::path& output,
                        const sandbox& box) {
  sandbox_request request;
  std::vector<std::string> inputs;
  const auto bind_file = [&](const fs::path& file) {
    const sandbox_mount m{file, "/link/" + std::to_string(request.mounts.size()) + "/" + file.filename().string(),
                          false};
    request.mounts.push_back(m);
    return box.visible(m);
  };
  for (const fs::path& object : objects) inputs.push_back(bind_file(object));
  const std::string archive = bind_file(tools.framework_archive);
  const sandbox_mount out{output.parent_path(), "/out", true};
  request.mounts.push_back(out);
  request.argv = {tools.compiler};
  request.argv.insert(request.argv.end(), tools.link_options.begin(), tools.link_options.end());
  // -s: no symbol table in the program, so that student code cannot look up the reference's
  // functions of a later task (linked for the tasks a test does not name) by reading its own
  // /proc/self/exe.
  request.argv.insert(request.argv.end(),
                      {"-Wl,--as-needed", "-s", "-o", box.visible(out) + "/" + output.filename().string()});
  request.argv.insert(request.argv.end(), inputs.begin(), inputs.end());
  request.argv.push_back(archive);
  for (const std::string& library : tools.libraries) {
    if (library.rfind("/usr/", 0) != 0 && library.rfind("-", 0) != 0) {
      request.argv.push_back(bind_file(library));
    } else {
      request.argv.push_back(library);
    }
  }
  request.cwd = out.inside;
  request.limits = compiler_limits(tools.sanitize);
  const sandbox_outcome outcome = box.run(request);
  if (outcome.what == sandbox_outcome::kind::not_started) throw std::runtime_error("the linker " + outcome.describe());
  build_step step;
  step.wall_s = outcome.wall_s;
  std::string log = combined_output(outcome);
  for (const sandbox_mount& m : request.mounts) replace_all(log, box.visible(m), m.host.filename().string());
  step.ok = outcome.ok() && fs::exists(output);
  step.log = trim_log(log);
  if (!outcome.ok() && outcome.what != sandbox_outcome::kind::exit_status) {
    step.log += "\nThe linker " + outcome.sentence();
  }
  return step;
}

std::string trim_log(const std::string& log, std::size_t max_lines, std::size_t max_bytes) {
  std::istringstream in(log);
  std::string line, kept;
  std::size_t lines = 0, total = 0;
  while (std::getline(in, line)) {
    ++total;
    if (lines < max_lines && kept.size() + line.size() < max_bytes) {
      kept += line + "\n";
      ++lines;
    }
  }
  if (total > lines) kept += "... (" + std::to_string(total - lines) + " more lines)\n";
  return kept;
}

}  // namespace grader
