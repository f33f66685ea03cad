# Tests of the grader's evaluation side (label "grader"): the test-file loader, gzip files (the
# student kit's expected outputs), each metric on
# hand-made outputs, the reference scoring full marks on every test file with its mistake models
# running, and the sample folders' shape. What the stubs and each sample score, through the whole
# grader, is tests/grader/cli/grading_tests.cpp.
find_package(nlohmann_json 3 REQUIRED)  # imported targets are per directory

add_executable(grader_evaluation_tests
  convention_tests.cpp
  gzip_file_tests.cpp
  loader_tests.cpp
  metric_tests.cpp
  reference_tests.cpp
  sample_tests.cpp)
target_include_directories(grader_evaluation_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grader_evaluation_tests PRIVATE grader_evaluation kit_catch_main)
# The assignments (KIT_ASSIGNMENTS) and their reference drivers, as "a0=<driver>,a1=<driver>,...".
get_property(kit_assignments GLOBAL PROPERTY KIT_ASSIGNMENTS)
set(reference_drivers "")
foreach(assignment IN LISTS kit_assignments)
  list(APPEND reference_drivers "${assignment}=$<TARGET_FILE:${assignment}_driver_reference>")
  add_dependencies(grader_evaluation_tests ${assignment}_driver_reference)
endforeach()
list(JOIN reference_drivers "," reference_drivers)
target_compile_definitions(grader_evaluation_tests PRIVATE
  GRADER_TESTS_DIR="${KIT_ROOT}/grader/tests"
  GRADER_SAMPLES_DIR="${KIT_ROOT}/grader/samples"
  GRADER_REFERENCE_DRIVERS="${reference_drivers}")
kit_catch_tests(grader_evaluation_tests PREFIX "grader/" LABELS grader)

# The drivers' scene code with the reference tasks (a2_tasks_reference includes A1's).
add_executable(grader_driver_tests driver_tests.cpp)
target_include_directories(grader_driver_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${KIT_ROOT}/grader/drivers
                                                       ${KIT_ROOT}/grader)
target_link_libraries(grader_driver_tests PRIVATE a2_tasks_reference kit_scene nlohmann_json::nlohmann_json
                                                  kit_catch_main)
kit_catch_tests(grader_driver_tests PREFIX "grader/" LABELS grader)
