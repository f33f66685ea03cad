#include <iomanip>

#include "commands.h"
#include "kit/export_kit.h"
#include "kit/gradescope_package.h"

namespace grader {

int run_export_kit(const manifest& kit, const std::filesystem::path& dir, int jobs, const sandbox& box,
                   std::ostream& out, std::ostream& log) {
  const kit_export e = export_kit(kit, dir, jobs, box, &log);
  out << "student kit: " << e.dir.string() << ", " << e.files << " files, " << std::fixed << std::setprecision(1)
      << double(e.bytes) / (1 << 20) << " MiB; public tests:";
  for (const auto& [name, n] : e.public_tests) out << " " << name << " " << n;
  out << "\n";
  if (e.leaks.empty()) {
    out << "scanned: no reference function body (" << e.secrets.bodies.size() << "), hidden test id ("
        << e.secrets.hidden_ids.size() << "), hidden test file or hidden expected output is in it\n";
    return 0;
  }
  for (const kit_leak& leak : e.leaks) log << "LEAK " << leak.file.string() << ": " << leak.what << "\n";
  log << "grader: the kit in " << e.dir.string() << " holds what students must not see (above); do not "
      << "hand it out\n";
  return 3;
}

int run_package_gradescope(const manifest& kit, const std::string& assignment, const std::filesystem::path& zip,
                           std::ostream& out) {
  const gradescope_package p = package_gradescope(kit, assignment, zip);
  out << "Gradescope autograder for " << assignment << ": " << p.zip.string() << ", " << p.files << " files, "
      << std::fixed << std::setprecision(2) << double(p.zip_bytes) / (1 << 20)
      << " MiB (docs/instructors/README.md, \"Gradescope\")\n";
  return 0;
}

}  // namespace grader
