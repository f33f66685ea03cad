# The framework's own tests (label "framework").
#   framework_tests           the framework alone; filled triangles are not linked
#                             (framework/course/fill_not_linked.cpp), wireframes are
#   framework_pipeline_tests  tests that fill triangles, with the reference A1 and A2 tasks
add_executable(framework_tests
  clip_tests.cpp
  viewport_tests.cpp
  line_tests.cpp
  buffer_tests.cpp
  image_io_tests.cpp
  texture_tests.cpp
  mipmap_tests.cpp
  triangle_tests.cpp
  sample_pattern_tests.cpp
  rasterizer_input_tests.cpp
  ${KIT_ROOT}/framework/course/fill_not_linked.cpp)
target_include_directories(framework_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(framework_tests PRIVATE kit_app kit_effects kit_catch_main)
kit_catch_tests(framework_tests PREFIX "framework/" LABELS framework)

add_executable(framework_pipeline_tests
  camera_plane_tests.cpp
  clear_tests.cpp)
target_include_directories(framework_pipeline_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(framework_pipeline_tests PRIVATE a2_tasks_reference kit_exact kit_catch_main)
kit_catch_tests(framework_pipeline_tests PREFIX "framework/" LABELS framework)
