# Hard cases of rasterization (label "robustness"); docs/instructors/robustness.md lists each case, the rule
# that decides it and the figure measured here.
#   robustness_coverage_tests   coverage by the exact core (framework/exact/exact_raster.h), and the batched
#                               core (exact_raster_batch.h) against the one-triangle path
#   robustness/llvmpipe_oracle  the same coverage against Mesa's llvmpipe, pixel for pixel
# The benchmarks raster_bench and depth_precision (bench/) use this folder's random meshes, clock,
# llvmpipe renderer and depth walls.
add_executable(robustness_coverage_tests coverage_tests.cpp batch_coverage_tests.cpp)
target_include_directories(robustness_coverage_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                             ${CMAKE_CURRENT_SOURCE_DIR}/../framework)
target_link_libraries(robustness_coverage_tests PRIVATE kit_exact kit_catch_main)
kit_catch_tests(robustness_coverage_tests PREFIX "robustness/" LABELS robustness)

# The llvmpipe oracle: Release only (it is no_asan, below).
if(NOT KIT_SANITIZE)
  # Mesa's llvmpipe through EGL's surfaceless platform and OpenGL ES 2 (Debian: libegl-mesa0,
  # libgl1-mesa-dri, libegl-dev, libgles-dev), for the oracle and bench/raster_bench.
  # (CMake's FindOpenGL knows GLES2 only from 3.27: pkg-config finds both.)
  find_package(PkgConfig)
  if(PkgConfig_FOUND)
    pkg_check_modules(KIT_EGL_GLES IMPORTED_TARGET egl glesv2)
  endif()
  if(KIT_EGL_GLES_FOUND)
    add_library(kit_llvmpipe_renderer STATIC llvmpipe_renderer.cpp)
    target_include_directories(kit_llvmpipe_renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(kit_llvmpipe_renderer PUBLIC PkgConfig::KIT_EGL_GLES Eigen3::Eigen)

    #   robustness_llvmpipe_oracle  coverage by the exact core against llvmpipe's, pixel for pixel
    # Skipped (exit status 77) where EGL or llvmpipe cannot be opened at run time. Labelled no_asan:
    # Mesa's driver allocates what it never frees (LeakSanitizer reports it at exit) and its
    # LLVM-compiled code is not instrumented.
    add_executable(robustness_llvmpipe_oracle llvmpipe_oracle.cpp)
    target_link_libraries(robustness_llvmpipe_oracle PRIVATE kit_llvmpipe_renderer kit_exact)
    add_test(NAME robustness/llvmpipe_oracle COMMAND robustness_llvmpipe_oracle)
    set_tests_properties(robustness/llvmpipe_oracle PROPERTIES LABELS "robustness;no_asan" SKIP_RETURN_CODE 77)
  else()
    message(STATUS "EGL or OpenGL ES 2 not found: the llvmpipe oracle is skipped (Debian: libegl-dev libgles-dev)")
    add_test(NAME robustness/llvmpipe_oracle
             COMMAND ${CMAKE_COMMAND} -E echo "skipped: EGL or OpenGL ES 2 (pkg-config egl glesv2) was not found when configuring")
    set_tests_properties(robustness/llvmpipe_oracle PROPERTIES LABELS "robustness;no_asan" SKIP_REGULAR_EXPRESSION "skipped")
  endif()
endif()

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
target_link_libraries(robustness_pipeline_tests PRIVATE a2_tasks_reference kit_exact kit_catch_main)
kit_catch_tests(robustness_pipeline_tests PREFIX "robustness/" LABELS robustness)

