#include <cstdlib>

#include "commands.h"
#include "sandbox/landlock.h"

namespace grader {

const sandbox& checked_sandbox(const manifest& kit, std::ostream& log) {
  const sandbox& box = sandbox::instance();
  // Bare rlimits hides no file from student code: only when asked for by name (the student
  // kit, with nothing hidden, needs no asking).
  const char* allow_unsafe = std::getenv("GRADER_ALLOW_UNSAFE_SANDBOX");
  if (box.mode() == sandbox_mode::rlimits && !box.landlock() && kit.has_reference &&
      !(allow_unsafe && std::string(allow_unsafe) == "1")) {
    throw std::runtime_error(
        "refusing to run student code in the bare rlimits sandbox (" + sandbox::fallback_reason() +
        (landlock_ruleset::abi() > 0 ? "" : "; and this kernel has no Landlock") +
        "): it hides no file, so a submission could read the reference, the hidden tests, the cached expected "
        "outputs and other submissions (docs/instructors/README.md, \"What a submission can reach\"). Install bubblewrap "
        "(Debian package bubblewrap) where user namespaces work, or use a kernel with Landlock; to grade anyway, "
        "unsafely, set GRADER_ALLOW_UNSAFE_SANDBOX=1");
  }
  if (box.mode() == sandbox_mode::rlimits) {
    log << "grader: sandbox in " << box.mode_name() << " mode: " << sandbox::fallback_reason() << ". "
        << (box.landlock() ? "Landlock limits what student code can reach; the resource limits hold."
                           : "Student code runs with resource limits and a private temporary folder, but "
                             "can read what the grader's user can (no Landlock on this kernel).")
        << "\n";
  }
  return box;
}

}  // namespace grader
