# kit_catch_tests(<target> PREFIX <prefix> LABELS <label> [TIMEOUT <seconds>]): registers each
# Catch2 test case of <target> as a CTest test labelled <label>, plus the CTest label of each of
# these Catch tags it has:
#   [slow]     a long end-to-end test (a whole grading or more): run_tests.sh --quick leaves it out
#   [no_asan]  not run in the sanitizer build (the test case says why)
# catch_discover_tests gives every test of one executable the same properties, so the tags'
# labels are added when CTest loads the tests, from the executable's own list of each tag's tests.
set(KIT_CATCH_TAG_LABELS slow no_asan)

function(kit_catch_tests target)
  cmake_parse_arguments(ARG "" "PREFIX;LABELS;TIMEOUT" "" ${ARGN})
  set(timeout 1500)  # CTest's default
  if(ARG_TIMEOUT)
    set(timeout ${ARG_TIMEOUT})
  endif()
  catch_discover_tests(${target} TEST_PREFIX "${ARG_PREFIX}" PROPERTIES LABELS ${ARG_LABELS} TIMEOUT ${timeout})
  set(label_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_tag_labels.cmake")
  file(GENERATE OUTPUT "${label_file}" CONTENT "# The CTest labels of ${target}'s Catch tags (tests/catch_tests.cmake).
if(EXISTS \"$<TARGET_FILE:${target}>\")
  execute_process(COMMAND \"$<TARGET_FILE:${target}>\" --list-test-names-only OUTPUT_VARIABLE all)
  if(all MATCHES \";\")
    message(FATAL_ERROR \"${target}: a Catch test case's name holds a ';', which catch_discover_tests splits into \"
                        \"two CTest tests that run nothing: rename it\")
  endif()
  set(tagged \"\")
  foreach(tag ${KIT_CATCH_TAG_LABELS})
    execute_process(COMMAND \"$<TARGET_FILE:${target}>\" \"[\${tag}]~[.]\" --list-test-names-only
                    OUTPUT_VARIABLE names)
    string(REPLACE \"\\n\" \";\" names \"\${names}\")
    foreach(name IN LISTS names)
      if(NOT name STREQUAL \"\")
        string(MD5 key \"\${name}\")
        list(APPEND labels_\${key} \${tag})
        list(APPEND tagged \"\${name}\")
      endif()
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES tagged)
  foreach(name IN LISTS tagged)
    string(MD5 key \"\${name}\")
    set_tests_properties(\"${ARG_PREFIX}\${name}\" PROPERTIES LABELS \"${ARG_LABELS};\${labels_\${key}}\")
  endforeach()
endif()
")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${label_file}")
endfunction()
