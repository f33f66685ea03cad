# Hard cases of rasterization (label "robustness"); docs/robustness.md lists each case, the rule
# that decides it and the figure measured here.
#   robustness_coverage_tests   coverage by the exact core (framework/exact_raster.h)
add_executable(robustness_coverage_tests coverage_tests.cpp)
target_include_directories(robustness_coverage_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                             ${CMAKE_CURRENT_SOURCE_DIR}/../framework)
target_link_libraries(robustness_coverage_tests PRIVATE kit_framework kit_catch_main)
catch_discover_tests(robustness_coverage_tests TEST_PREFIX "robustness/" PROPERTIES LABELS "robustness")

#   robustness_pipeline_tests   beyond coverage: near-plane clipping, perspective-correct
#                               interpolation, depth precision and ties, extreme projections and
#                               rotations, barycentric coordinates, non-finite vertices; full
#                               pipeline renders use the reference A1 and A2 tasks
add_executable(robustness_pipeline_tests
  pipeline_near_plane_tests.cpp
  pipeline_perspective_tests.cpp
  pipeline_depth_tests.cpp
  pipeline_projection_tests.cpp
  pipeline_barycentric_tests.cpp
  pipeline_nonfinite_tests.cpp)
target_include_directories(robustness_pipeline_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                             ${CMAKE_CURRENT_SOURCE_DIR}/../framework)
target_link_libraries(robustness_pipeline_tests PRIVATE a2_tasks_reference kit_framework kit_catch_main)
catch_discover_tests(robustness_pipeline_tests TEST_PREFIX "robustness/" PROPERTIES LABELS "robustness")

#   depth_precision             a command, not a test: the smallest separable distance in the
#                               float depth buffer against the distance from the eye, as the
#                               tables of docs/robustness.md
add_executable(depth_precision depth_precision_main.cpp)
target_include_directories(depth_precision PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../framework)
target_link_libraries(depth_precision PRIVATE a2_tasks_reference kit_framework)
