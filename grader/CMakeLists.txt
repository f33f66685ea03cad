# The autograder (docs/instructors/grader.md). In the student kit (no reference/) the same sources build the
# grader in "kit mode": it runs `selftest` on the expected outputs in grader/expected/.
#
# One library per folder, each linking only the folders below it (a header is included as
# "<folder>/<file>.h" from grader/):
#   cli/         build/bin/grader: parses the command line and calls commands/
#   commands/    what each command does: batch (resumable), selftest, bench, list, rubric, ...
#   kit/         the student kit's export and scan, the Gradescope package, the rubric tables
#   grading/     one submission: intake, the reference side, compile, link plan, runs, scores
#   results/     format-neutral scoring, then results.json (Gradescope's, PrairieLearn's),
#                report.html, the gradebook and the result table
#   toolchain/   compiling and linking in the sandbox, precompiled headers, symbol tables
#   evaluation/  test files, reading a driver's outputs, the metrics, mistakes and feedback
#   sandbox/     processes in bubblewrap (or rlimits) with Landlock, seccomp and a cgroup; the
#                runner of a batch of driver runs
#   common/      files written atomically, temporary folders, hashes, the job pool, the manifest
#   drivers/     the per-assignment drivers that run a submission's code on a test's input
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(common)
add_subdirectory(sandbox)
add_subdirectory(toolchain)
add_subdirectory(evaluation)
if(KIT_HAS_REFERENCE)
  add_subdirectory(drivers)   # the per-assignment drivers; <a>_driver_reference built with reference/
endif()
add_subdirectory(results)
add_subdirectory(grading)
add_subdirectory(kit)
add_subdirectory(commands)
add_subdirectory(cli)
