# Hard cases of rasterization (label "robustness"); docs/robustness.md lists each case, the rule
# that decides it and the figure measured here.
#   robustness_coverage_tests   coverage by the exact core (framework/exact_raster.h)
add_executable(robustness_coverage_tests coverage_tests.cpp)
target_include_directories(robustness_coverage_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                             ${CMAKE_CURRENT_SOURCE_DIR}/../framework)
target_link_libraries(robustness_coverage_tests PRIVATE kit_framework kit_catch_main)
catch_discover_tests(robustness_coverage_tests TEST_PREFIX "robustness/" PROPERTIES LABELS "robustness")
