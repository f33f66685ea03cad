# The autograder (instructor repository only; docs/grader.md).
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(evaluation)  # library grader_evaluation: test files, metrics, mistakes, feedback
add_subdirectory(drivers)     # the per-assignment drivers; <a>_driver_reference built with reference/
add_subdirectory(cli)         # build/bin/grader: intake, sandbox, build, run, results, report, batch
