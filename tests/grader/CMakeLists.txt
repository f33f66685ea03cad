# Tests of the grader (label "grader"), in folders after grader/'s: evaluation/ (test files,
# metrics, the reference's full marks), sandbox/, grading/ (intake, zips), toolchain/ (functions
# extracted alone) and results/ (the formats of what the grader writes) make grader_cli_tests;
# cli/ holds the whole gradings through build/bin/grader (grader_grading_tests).
find_package(nlohmann_json 3 REQUIRED)  # imported targets are per directory

# A program that misbehaves on purpose. Built without the sanitizers, whose shadow memory would
# not fit the sandbox's address-space limit.
add_executable(hostile_program sandbox/hostile_program.cpp)
target_compile_options(hostile_program PRIVATE -fno-sanitize=all)
target_link_options(hostile_program PRIVATE -fno-sanitize=all)
target_link_libraries(hostile_program PRIVATE nlohmann_json::nlohmann_json)

# The grader's pieces: the sandbox against hostile programs, batches of runs and their limits,
# intake and zips, functions extracted from an object alone, results.json against Gradescope's and PrairieLearn's formats, report,
# gradebook, atomic writes.
add_executable(grader_cli_tests
  sandbox/driver_batch_tests.cpp
  sandbox/limits_tests.cpp
  sandbox/sandbox_tests.cpp
  grading/intake_tests.cpp
  grading/test_zip.cpp
  toolchain/extract_functions_tests.cpp
  results/gradescope_schema.cpp
  results/likeliest_mistake_tests.cpp
  results/output_tests.cpp
  results/prairielearn_schema.cpp)
target_include_directories(grader_cli_tests PRIVATE sandbox grading results)
target_link_libraries(grader_cli_tests PRIVATE grader_grading kit_catch_main)
target_compile_definitions(grader_cli_tests PRIVATE
  HOSTILE_PROGRAM="$<TARGET_FILE:hostile_program>"
  KIT_ROOT="${KIT_ROOT}"
  GRADER_MANIFEST="${CMAKE_BINARY_DIR}/grader/manifest.json")
add_dependencies(grader_cli_tests hostile_program kit_course kit_exact kit_scene grader_runner)
kit_catch_tests(grader_cli_tests PREFIX "grader/cli/" LABELS grader)

add_subdirectory(evaluation)
add_subdirectory(cli)
