#include "toolchain/extract_functions.h"

#include <stdexcept>

#include "toolchain/engine_calls.h"

namespace grader {
namespace fs = std::filesystem;

namespace {

// One tool on the object in the sandbox: `in` read-only, `out_dir` writable; its argv holds
// {in} and {out} where the visible paths go.
build_step run_tool(const std::string& what, std::vector<std::string> argv, const fs::path& in, const fs::path& out,
                    const sandbox& box) {
  const sandbox_mount input{in, "/in/" + in.filename().string(), false};
  const sandbox_mount output{out.parent_path(), "/out", true};
  for (std::string& arg : argv) {
    if (arg == "{in}") arg = box.visible(input);
    if (arg == "{out}") arg = box.visible(output) + "/" + out.filename().string();
  }
  sandbox_request request;
  request.argv = std::move(argv);
  request.mounts = {input, output};
  request.cwd = output.inside;
  request.limits.wall_s = 60;
  request.limits.cpu_s = 30;
  request.limits.address_space = 2ull << 30;
  request.limits.processes = 4;
  request.limits.memory = 2ull << 30;
  request.limits.file_size = 512ull << 20;
  const sandbox_outcome outcome = box.run(request);
  if (outcome.what == sandbox_outcome::kind::not_started) throw std::runtime_error(what + " " + outcome.describe());
  build_step step;
  step.wall_s = outcome.wall_s;
  step.ok = outcome.ok() && fs::exists(out);
  if (!step.ok) {
    step.log = trim_log(outcome.err + outcome.out);
    step.log += "(" + what + " " + outcome.describe() + ")\n";
  }
  return step;
}

bool is_triangle_member(const std::string& m) {
  return m.rfind("_ZN8Triangle", 0) == 0 || m.rfind("_ZNK8Triangle", 0) == 0;
}

}  // namespace

const std::vector<std::string>& extraction_flags() {
  static const std::vector<std::string> flags = {"-ffunction-sections", "-fdata-sections"};
  return flags;
}

build_step extract_functions(const fs::path& object, const std::set<std::string>& keep, const fs::path& output,
                             const sandbox& box) {
  if (keep.empty()) throw std::invalid_argument("extract_functions: no function to keep");
  const fs::path kept = output.parent_path() / (output.stem().string() + ".kept.o");
  std::vector<std::string> ld = {"/usr/bin/ld", "-r", "--gc-sections"};
  for (const std::string& name : keep) ld.insert(ld.end(), {"-u", name});
  ld.insert(ld.end(), {"-o", "{out}", "{in}"});
  build_step step = run_tool("ld -r", ld, object, kept, box);
  if (!step.ok) return step;
  std::vector<std::string> objcopy = {"/usr/bin/objcopy", "--remove-section=.group"};
  for (const std::string& name : keep) objcopy.push_back("--keep-global-symbol=" + name);
  objcopy.insert(objcopy.end(), {"--strip-unneeded", "{in}", "{out}"});
  const build_step copied = run_tool("objcopy", objcopy, kept, output, box);
  std::error_code ignored;
  fs::remove(kept, ignored);
  step.ok = copied.ok;
  step.log += copied.log;
  step.wall_s += copied.wall_s;
  return step;
}

std::vector<std::string> own_class_references(const object_symbols& extracted) {
  std::set<std::string> names;
  for (const std::string& name : extracted.undefined) {
    if (in_namespace_rst(name) || is_triangle_member(name)) names.insert(demangled(name));
  }
  return {names.begin(), names.end()};
}

}  // namespace grader
