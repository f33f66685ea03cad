# grader_evaluation: the trusted side of grading. data/: what it reads and writes (test files, the
# task-function table, a driver's outputs and the student kit's, gzip-compressed with zlib, a
# test's screen geometry, PNGs written with zlib); metrics/: the metrics; here: evaluate (a test's
# verdict), the classic mistakes and the feedback (messages, ASCII rasters, PNG triples).
find_package(ZLIB REQUIRED)
add_library(grader_evaluation STATIC
  data/test_spec.cpp
  data/functions.cpp
  data/outputs.cpp
  data/gzip_file.cpp
  data/geometry.cpp
  metrics/metric_matrix.cpp
  metrics/metric_boolean.cpp
  metrics/metric_coverage.cpp
  metrics/shared_edges.cpp
  metrics/metric_image.cpp
  data/png_file.cpp
  data/rubric_file.cpp
  feedback.cpp
  mistakes.cpp
  evaluate.cpp)
target_include_directories(grader_evaluation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(grader_evaluation PUBLIC nlohmann_json::nlohmann_json kit_scene ZLIB::ZLIB)
# A test's "scene_file" is relative to the repository (the student kit's root, in the kit).
target_compile_definitions(grader_evaluation PRIVATE GRADER_REPOSITORY_ROOT="${KIT_ROOT}")
