# grader_evaluation: the trusted side of grading. Test files (test_spec.cpp), reading a driver's
# outputs (and the student kit's, gzip-compressed with zlib), the metrics, the classic mistakes and
# the feedback (messages, ASCII rasters, PNG triples, PNGs written with zlib).
find_package(ZLIB REQUIRED)
add_library(grader_evaluation STATIC
  test_spec.cpp
  functions.cpp
  outputs.cpp
  gzip_file.cpp
  geometry.cpp
  metric_matrix.cpp
  metric_boolean.cpp
  metric_coverage.cpp
  shared_edges.cpp
  metric_image.cpp
  feedback.cpp
  png_file.cpp
  mistakes.cpp
  evaluate.cpp)
target_include_directories(grader_evaluation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grader_evaluation PUBLIC nlohmann_json::nlohmann_json kit_scene ZLIB::ZLIB)
# A test's "scene_file" is relative to the repository (the student kit's root, in the kit).
target_compile_definitions(grader_evaluation PRIVATE GRADER_REPOSITORY_ROOT="${KIT_ROOT}")
