# The benchmarks: commands that measure and print (or write into docs/) what the kit's code costs
# and how accurate it is; not tests (no CTest test runs them). Release only, in the instructor's
# repository (top-level CMakeLists.txt). They measure with the code the tests check, which stays in
# one place both use: the accuracy library of tests/accuracy/ (kit_accuracy: ground truth, errors,
# filters, plots) and tests/robustness/ (random meshes, the clock, the llvmpipe renderer, the depth
# walls).
#   effects_bench    what each effect of the scene pipeline costs (docs/students/effects.md)
#   accuracy_bench   every quality setting's error against the ground truth beside its time, on the
#                    bundled stress scenes (docs/students/accuracy.md); accuracy_report.* writes its tables,
#                    plots and heatmaps, quality_settings.* lists the settings
#   raster_bench     the exact core against a naive loop and llvmpipe (docs/instructors/performance.md)
#   depth_precision  the smallest separable distance in the float depth buffer against the
#                    distance from the eye, as the tables of docs/instructors/robustness.md
#   a3_frame_rate    A3's reference, frames per second per mode (docs/instructors/performance.md)
set(kit_robustness_dir ${KIT_ROOT}/tests/robustness)

add_executable(effects_bench effects_bench.cpp)
target_link_libraries(effects_bench PRIVATE kit_effects)
target_compile_definitions(effects_bench PRIVATE KIT_SCENES_DIR="${KIT_ROOT}/scenes")

add_executable(accuracy_bench accuracy_bench.cpp accuracy_report.cpp quality_settings.cpp)
target_include_directories(accuracy_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(accuracy_bench PRIVATE kit_accuracy)
target_compile_definitions(accuracy_bench PRIVATE KIT_SCENES_DIR="${KIT_ROOT}/scenes" KIT_DOCS_DIR="${KIT_ROOT}/docs/students")

add_executable(raster_bench raster_bench.cpp)
target_include_directories(raster_bench PRIVATE ${kit_robustness_dir})
target_link_libraries(raster_bench PRIVATE kit_exact)
if(TARGET kit_llvmpipe_renderer)
  target_link_libraries(raster_bench PRIVATE kit_llvmpipe_renderer)
  target_compile_definitions(raster_bench PRIVATE KIT_HAVE_LLVMPIPE)
endif()

add_executable(depth_precision depth_precision.cpp)
target_include_directories(depth_precision PRIVATE ${kit_robustness_dir} ${KIT_ROOT}/tests/framework)
target_link_libraries(depth_precision PRIVATE a2_tasks_reference kit_exact)

if(TARGET a3_tasks_reference)
  add_executable(a3_frame_rate a3_frame_rate.cpp)
  target_link_libraries(a3_frame_rate PRIVATE a3_tasks_reference kit_scene CLI11::CLI11)
endif()
