# Tests of the grader's evaluation side (label "grader"): the test-file loader, gzip files (the
# student kit's expected outputs), each metric on hand-made outputs, the reference scoring full
# marks on every test file, the stubs scoring nothing, and each bundled sample submission losing
# exactly the tests of its mistake, named.
#
# Drivers for the samples and the stubs, one per set of tasks a test names (the tasks from the
# sample, every other task file from reference/), as the grader links them:
#   <variant dir>/<a>_<sample>_<tasks joined by '-'>
#
# The sanitizer build (KIT_SANITIZE) builds no variants and registers none of the tests that
# run them (tagged [variants]): what a sample or the stubs score does not depend on the build,
# and the Release build checks it; compiling and running some 90 variants under ASan cost CI a
# quarter of an hour. The reference's drivers still run every test file under the sanitizers.
find_package(nlohmann_json 3 REQUIRED)  # imported targets are per directory

set(task_sets_a0 A0T1 A0T2 A0T3 A0T4 A0T5 A0T6 A0T7)
set(task_sets_a1 A1T1 A1T2 A1T1-A1T2 A1T3 A1T4)
set(task_sets_a2 A2T1 A2T2 A2T3)
set(task_sets_a3 A3T1 A3T2 A3T3 A3T4 A3T5 A3T6)

set(variants "")
if(KIT_SANITIZE)
  set(variant_assignments "")
  set(variant_tests TEST_SPEC "~[variants]")
else()
  set(variant_assignments a0 a1 a2 a3)
  set(variant_tests "")  # every test
endif()
foreach(assignment IN LISTS variant_assignments)
  file(GLOB samples LIST_DIRECTORIES true RELATIVE ${KIT_ROOT}/grader/samples/${assignment}
       ${KIT_ROOT}/grader/samples/${assignment}/*)
  set(folders "")
  foreach(sample IN LISTS samples)
    if(IS_DIRECTORY ${KIT_ROOT}/grader/samples/${assignment}/${sample})
      list(APPEND folders "${sample}=${KIT_ROOT}/grader/samples/${assignment}/${sample}")
    endif()
  endforeach()
  list(APPEND folders "stubs=${KIT_ROOT}/assignments/${assignment}")
  foreach(entry IN LISTS folders)
    string(REPLACE "=" ";" parts "${entry}")
    list(GET parts 0 sample)
    list(GET parts 1 folder)
    foreach(set IN LISTS task_sets_${assignment})
      string(REPLACE "-" ";" tasks "${set}")
      set(target ${assignment}_${sample}_${set})
      grader_driver_variant(${target} ${assignment} "${folder}" ${tasks})
      list(APPEND variants ${target})
    endforeach()
  endforeach()
endforeach()

add_executable(grader_evaluation_tests
  gzip_file_tests.cpp
  loader_tests.cpp
  metric_tests.cpp
  reference_tests.cpp
  sample_tests.cpp)
target_include_directories(grader_evaluation_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grader_evaluation_tests PRIVATE grader_evaluation kit_catch_main)
target_compile_definitions(grader_evaluation_tests PRIVATE
  GRADER_TESTS_DIR="${KIT_ROOT}/grader/tests"
  GRADER_SAMPLES_DIR="${KIT_ROOT}/grader/samples"
  GRADER_VARIANT_DIR="${GRADER_VARIANT_DIR}"
  A0_DRIVER="$<TARGET_FILE:a0_driver_reference>"
  A1_DRIVER="$<TARGET_FILE:a1_driver_reference>"
  A2_DRIVER="$<TARGET_FILE:a2_driver_reference>"
  A3_DRIVER="$<TARGET_FILE:a3_driver_reference>")
add_dependencies(grader_evaluation_tests a0_driver_reference a1_driver_reference a2_driver_reference a3_driver_reference
                 ${variants})
catch_discover_tests(grader_evaluation_tests TEST_PREFIX "grader/" ${variant_tests}
                     PROPERTIES LABELS "grader")

# The drivers' scene code with the reference tasks (a2_tasks_reference includes A1's).
add_executable(grader_driver_tests driver_tests.cpp)
target_include_directories(grader_driver_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${KIT_ROOT}/grader/drivers
                                                       ${KIT_ROOT}/grader)
target_link_libraries(grader_driver_tests PRIVATE a2_tasks_reference kit_scene kit_framework nlohmann_json::nlohmann_json
                                                  kit_catch_main)
catch_discover_tests(grader_driver_tests TEST_PREFIX "grader/" PROPERTIES LABELS "grader")
