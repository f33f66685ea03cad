# The project's own tests (instructor repository only): framework, reference solutions, apps and
# scripts. Each folder registers its CTest tests.

# kit_discover_no_asan(<target> <prefix> <timeout> <no_asan timeout>): the Catch tests of <target>
# with the label grader, those tagged [no_asan] with the label no_asan too (run_tests.sh leaves
# them out of the sanitizers' run; say why where they are tagged) and their own time limit.
# catch_discover_tests cannot pass a list of labels: no_asan is added once the tests are known.
function(kit_discover_no_asan target prefix timeout no_asan_timeout)
  catch_discover_tests(${target} TEST_PREFIX "${prefix}" TEST_SPEC "~[no_asan]"
                       PROPERTIES LABELS "grader" TIMEOUT ${timeout})
  catch_discover_tests(${target} TEST_PREFIX "${prefix}" TEST_SPEC "[no_asan]" TEST_LIST ${target}_no_asan
                       PROPERTIES LABELS "grader" TIMEOUT ${no_asan_timeout})
  set(labels "${CMAKE_CURRENT_BINARY_DIR}/${target}_no_asan_labels.cmake")
  file(WRITE "${labels}"
       "foreach(test IN LISTS ${target}_no_asan)\n"
       "  set_tests_properties(\"\${test}\" PROPERTIES LABELS \"grader;no_asan\")\n"
       "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels}")
endfunction()

add_subdirectory(framework)
add_subdirectory(reference)
add_subdirectory(apps)
add_subdirectory(grader)
add_subdirectory(kit)
add_subdirectory(robustness)
add_subdirectory(scene)
add_subdirectory(effects)
add_subdirectory(accuracy)
