# Accuracy against exact ground truth (label "accuracy"); docs/students/accuracy.md.
#   accuracy_tests  exact area coverage (framework/exact/coverage_area.h) and the sanity anchor: sample
#                   patterns' coverage error on straight edges against published figures; the
#                   error figures, heatmaps and error-time plots of the accuracy report; its ground
#                   truth, renderers and filters against each other and the scene pipeline
# kit_accuracy: the measuring code, used by these tests and by bench/accuracy_bench.
add_library(kit_accuracy STATIC edge_sampling_error.cpp image_error.cpp error_time_plot.cpp screen_geometry.cpp
                                ground_truth.cpp point_sampling.cpp post_filters.cpp checker_texture.cpp)
target_include_directories(kit_accuracy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/../robustness)
target_link_libraries(kit_accuracy PUBLIC kit_effects)

add_executable(accuracy_tests coverage_area_tests.cpp edge_sampling_error_tests.cpp image_error_tests.cpp
                              ground_truth_tests.cpp)
target_link_libraries(accuracy_tests PRIVATE kit_accuracy kit_catch_main)
target_compile_definitions(accuracy_tests PRIVATE KIT_SCENES_DIR="${KIT_ROOT}/scenes")
kit_catch_tests(accuracy_tests PREFIX "accuracy/" LABELS accuracy)

