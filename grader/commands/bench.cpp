#include "bench.h"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>

#include "common/temp_dir.h"
#include "grading/sample_overlay.h"
#include "sandbox/process.h"

extern char** environ;

namespace grader {
namespace fs = std::filesystem;

namespace {

double timed(const std::vector<std::string>& argv, const std::string& what) {
  process_spec spec;
  spec.argv = argv;
  for (char** e = environ; *e; ++e) spec.env.push_back(*e);
  spec.limits.capture_bytes = 1 << 20;
  spec.limits.output_kill_bytes = 1ull << 30;
  const process_result r = run_process(spec);
  if (!r.started || !r.exited || r.exit_code != 0) {
    throw std::runtime_error(what + " failed (status " + std::to_string(r.exit_code) + "):\n" + r.err + r.out);
  }
  return r.wall_s;
}

}  // namespace

void write_reference_submission(const manifest& kit, const std::string& assignment, const fs::path& folder) {
  fs::create_directories(folder);
  for (const task_file& task : kit.assignment(assignment).tasks)
    fs::copy_file(kit.reference(assignment, task.file), folder / task.file, fs::copy_options::overwrite_existing);
}

int run_bench(const manifest& kit, const std::string& assignment, const fs::path& submission, int count,
              std::ostream& out) {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  temp_dir work("grader-bench-");
  fs::path source = submission;
  if (source.empty()) {
    // The reference's task files, as a student would hand them in.
    source = work.path() / "reference-submission";
    write_reference_submission(kit, assignment, source);
  }
  const std::vector<std::string> base = {self.string(), "--manifest", kit.file.string()};
  const auto with = [&](std::vector<std::string> args) {
    std::vector<std::string> argv = base;
    argv.insert(argv.end(), args.begin(), args.end());
    return argv;
  };

  const double reference = timed(with({"reference", assignment, "--jobs", "2"}), "grader reference");
  const double one_j1 =
      timed(with({"grade", assignment, source.string(), "--out", (work.path() / "one-j1").string()}), "grader grade");
  const double one_j2 =
      timed(with({"grade", assignment, source.string(), "--out", (work.path() / "one-j2").string(), "--jobs", "2"}),
            "grader grade --jobs 2");
  const fs::path folder = work.path() / "batch";
  fs::create_directories(folder);
  for (int i = 0; i < count; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "student%02d", i + 1);
    if (fs::is_directory(source)) {
      // A bundled sample is copied whole: its correct/ first (sample_overlay.h).
      const fs::path base = sample_base(source, kit, kit.assignment(assignment));
      if (!base.empty()) fs::copy(base, folder / name, fs::copy_options::recursive);
      fs::copy(source, folder / name, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    } else {
      fs::copy_file(source, folder / (std::string(name) + source.extension().string()));
    }
  }
  const std::string n = std::to_string(count);
  const double batch_j1 =
      timed(with({"batch", assignment, folder.string(), "--out", (work.path() / "b1").string(), "--jobs", "1"}),
            "grader batch --jobs 1");
  const double batch_j2 =
      timed(with({"batch", assignment, folder.string(), "--out", (work.path() / "b2").string(), "--jobs", "2"}),
            "grader batch --jobs 2");
  char text[1024];
  std::snprintf(text, sizeof(text),
                "grader bench %s (%ld cores)\n"
                "  reference (cache check)         %6.2f s\n"
                "  grade one submission, --jobs 1  %6.2f s\n"
                "  grade one submission, --jobs 2  %6.2f s\n"
                "  batch of %d, --jobs 1           %6.2f s  (%.2f s per submission)\n"
                "  batch of %d, --jobs 2           %6.2f s  (%.2f s per submission)\n",
                assignment.c_str(), ::sysconf(_SC_NPROCESSORS_ONLN), reference, one_j1, one_j2, count, batch_j1,
                batch_j1 / count, count, batch_j2, batch_j2 / count);
  out << text;
  return 0;
}

}  // namespace grader
