# Whole gradings through build/bin/grader (label "grader"): hostile submissions, the samples,
# the integrity of the reference cache and the link plan, batch resume, submissions in the course's
# own layout (fixtures in course_layout/).
find_package(nlohmann_json 3 REQUIRED)  # imported targets are per directory

# Whole gradings through build/bin/grader.
add_executable(grader_grading_tests grading_tests.cpp grading_helpers.cpp course_layout_tests.cpp ../results/gradescope_schema.cpp
  ../results/prairielearn_schema.cpp integrity_cache_tests.cpp integrity_descriptor_tests.cpp integrity_limits_tests.cpp
  integrity_link_tests.cpp integrity_measure_tests.cpp integrity_mode_tests.cpp student_api_tests.cpp ../grading/test_zip.cpp)
target_include_directories(grader_grading_tests PRIVATE ../results ../grading)
find_package(ZLIB REQUIRED)  # test_zip.cpp
target_link_libraries(grader_grading_tests PRIVATE grader_commands kit_catch_main ZLIB::ZLIB)
target_compile_definitions(grader_grading_tests PRIVATE
  GRADER_EXE="$<TARGET_FILE:grader>"
  GRADER_MANIFEST="${CMAKE_BINARY_DIR}/grader/manifest.json")
add_dependencies(grader_grading_tests grader)
# Tags (tests/catch_tests.cmake): [slow] on every whole grading but a few quick ones (a crash, a
# corrupt zip, usage errors); [no_asan] on those the sanitizer build does not run:
# - allocating without bound: the sanitizers need terabytes of address space and the memory limit
#   of that build is their own;
# - what does not depend on the build and costs minutes under ASan: the reference's full marks and
#   the samples' scores, the self-test, the tie rules, --tests, PrairieLearn's format, the sandbox's
#   containment of each hostile program (the sandbox itself runs under the sanitizers in
#   grader_cli_tests) and the batch killed and resumed. The sanitizers still grade the stubs of
#   every assignment, a crashing submission, a corrupt zip, usage errors and a batch.
kit_catch_tests(grader_grading_tests PREFIX "grader/cli/" LABELS grader TIMEOUT 900)

# The handouts' rubric tables are what grader/rubrics and grader/tests say today (and each
# rubric row's points are the sum of its tests').
get_property(kit_assignments GLOBAL PROPERTY KIT_ASSIGNMENTS)
foreach(assignment IN LISTS kit_assignments)
  add_test(NAME grader.rubric_in_handout_${assignment}
           COMMAND grader --manifest ${CMAKE_BINARY_DIR}/grader/manifest.json rubric ${assignment}
                   --handout ${KIT_ROOT}/assignments/${assignment}/README.md --check)
  set_tests_properties(grader.rubric_in_handout_${assignment} PROPERTIES LABELS "grader")
endforeach()
