# The student kit (grader export-kit, docs/instructors/grader.md "The student kit"): an export holds the public
# tests with their expected outputs and nothing hidden, the scan finds each kind of planted leak,
# and the grader in kit mode self-tests on the shipped outputs. That an exported kit configures,
# builds and self-tests on its own, with this repository out of reach, is build_exported_kit.sh:
# it builds the framework and the grader from scratch (6 to 12 minutes on 2 busy cores), too slow for
# CTest.
find_package(nlohmann_json 3 REQUIRED)  # imported targets are per directory

add_executable(kit_export_tests kit_export_tests.cpp)
target_link_libraries(kit_export_tests PRIVATE grader_commands kit_catch_main)
# KIT_MODE_BUILD_DIR: where the kit-mode grader keeps its cache (headers, driver objects), kept
# between runs like the build's own grader-cache.
target_compile_definitions(kit_export_tests PRIVATE GRADER_MANIFEST="${CMAKE_BINARY_DIR}/grader/manifest.json"
                                                    KIT_MODE_BUILD_DIR="${CMAKE_CURRENT_BINARY_DIR}/kit-mode")
add_dependencies(kit_export_tests kit_course kit_exact kit_scene)
kit_catch_tests(kit_export_tests PREFIX "kit/" LABELS kit TIMEOUT 1800)

# The Gradescope package run as Gradescope runs it, in a stand-in for /autograder
# (gradescope_package.sh): setup.sh configures and builds the grader from the zip's sources, then
# the samples of a1 are graded by run_autograder and by this build's grader, and the failures still
# write results.json. The build inside takes most of its time (slow); the student kit's tests run
# in the Release build only (tests/CMakeLists.txt).
add_test(NAME kit.gradescope_package_grades_the_samples_as_grader_grade
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gradescope_package.sh ${CMAKE_BINARY_DIR} a1)
set_tests_properties(kit.gradescope_package_grades_the_samples_as_grader_grade
                     PROPERTIES LABELS "kit;slow" TIMEOUT 2400)
