# Tests of the grader's infrastructure (label "grader"): intake, zips, the sandbox against
# hostile programs, results.json against Gradescope's format, report, gradebook, atomic writes;
# and, with build/bin/grader, whole gradings: hostile submissions, samples, batch resume.

find_package(nlohmann_json 3 REQUIRED)  # imported targets are per directory

# A program that misbehaves on purpose. Built without the sanitizers, whose shadow memory would
# not fit the sandbox's address-space limit.
add_executable(hostile_program hostile_program.cpp)
target_compile_options(hostile_program PRIVATE -fno-sanitize=all)
target_link_options(hostile_program PRIVATE -fno-sanitize=all)
target_link_libraries(hostile_program PRIVATE nlohmann_json::nlohmann_json)

add_executable(grader_cli_tests
  driver_batch_tests.cpp
  gradescope_schema.cpp
  intake_tests.cpp
  output_tests.cpp
  prairielearn_schema.cpp
  sandbox_tests.cpp
  test_zip.cpp)
target_link_libraries(grader_cli_tests PRIVATE grader_cli grader_evaluation kit_catch_main)
target_compile_definitions(grader_cli_tests PRIVATE
  HOSTILE_PROGRAM="$<TARGET_FILE:hostile_program>"
  KIT_ROOT="${KIT_ROOT}"
  GRADER_MANIFEST="${CMAKE_BINARY_DIR}/grader/manifest.json")
add_dependencies(grader_cli_tests hostile_program kit_framework grader_runner)
catch_discover_tests(grader_cli_tests TEST_PREFIX "grader/cli/" PROPERTIES LABELS "grader")

# Whole gradings through build/bin/grader.
add_executable(grader_grading_tests grading_tests.cpp gradescope_schema.cpp prairielearn_schema.cpp)
target_link_libraries(grader_grading_tests PRIVATE grader_cli kit_catch_main)
target_compile_definitions(grader_grading_tests PRIVATE
  GRADER_EXE="$<TARGET_FILE:grader>"
  GRADER_MANIFEST="${CMAKE_BINARY_DIR}/grader/manifest.json")
add_dependencies(grader_grading_tests grader)
# Tagged [no_asan] (run_tests.sh skips the label no_asan in the sanitizers' build):
# - allocating without bound: the sanitizers need terabytes of address space and the memory limit
#   of that build is their own;
# - the reference's full marks and the samples' scores through the whole grader: what they score
#   does not depend on the build, and under ASan they took 13 of CI's minutes. The sanitizers
#   still run the grader on the reference (selftest), the stubs, every hostile program and batch.
catch_discover_tests(grader_grading_tests TEST_PREFIX "grader/cli/" TEST_SPEC "~[no_asan]"
                     PROPERTIES LABELS "grader" TIMEOUT 900)
catch_discover_tests(grader_grading_tests TEST_PREFIX "grader/cli/" TEST_SPEC "[no_asan]"
                     TEST_LIST grader_no_asan_tests PROPERTIES LABELS "grader" TIMEOUT 900)
# catch_discover_tests cannot pass a list of labels: no_asan is added once the tests are known.
set(no_asan_labels "${CMAKE_CURRENT_BINARY_DIR}/grader_no_asan_labels.cmake")
file(WRITE "${no_asan_labels}"
     "foreach(test IN LISTS grader_no_asan_tests)\n"
     "  set_tests_properties(\"\${test}\" PROPERTIES LABELS \"grader;no_asan\")\n"
     "endforeach()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${no_asan_labels}")

# The handouts' rubric tables are what grader/rubrics and grader/tests say today (and each
# rubric row's points are the sum of its tests').
foreach(assignment a0 a1 a2 a3)
  add_test(NAME grader.rubric_in_handout_${assignment}
           COMMAND grader --manifest ${CMAKE_BINARY_DIR}/grader/manifest.json rubric ${assignment}
                   --handout ${KIT_ROOT}/assignments/${assignment}/README.md --check)
  set_tests_properties(grader.rubric_in_handout_${assignment} PROPERTIES LABELS "grader")
endforeach()
