# build/bin/grader: intake, sandbox, compile and link, runs, reference cache, results.json,
# report.html, batch and gradebook (docs/grader.md). The pieces are the library grader_cli; the
# executable adds the evaluation library (test files, metrics, mistakes).

# What the grader needs to know about this build (framework/kit.cmake).
kit_grader_manifest("${CMAKE_BINARY_DIR}/grader/manifest.json")

add_library(grader_cli STATIC
  atomic_file.cpp
  batch.cpp
  batch_plan.cpp
  cgroup.cpp
  bench.cpp
  compile.cpp
  content_hash.cpp
  driver_batch.cpp
  driver_run.cpp
  export_kit.cpp
  grade.cpp
  gradebook.cpp
  gradescope_package.cpp
  intake.cpp
  job_pool.cpp
  kit_scan.cpp
  landlock.cpp
  manifest.cpp
  output_folder.cpp
  precompiled_header.cpp
  prairielearn_results.cpp
  process.cpp
  reference_cache.cpp
  report.cpp
  result_table.cpp
  rubric.cpp
  results.cpp
  sample_overlay.cpp
  sandbox.cpp
  seccomp_filter.cpp
  selftest.cpp
  submission_output.cpp
  symbols.cpp
  temp_dir.cpp
  test_selection.cpp
  zip_archive.cpp)
target_include_directories(grader_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(Threads REQUIRED)
target_link_libraries(grader_cli PUBLIC nlohmann_json::nlohmann_json Threads::Threads)

# The runner of a batch of tests in one sandbox (runner.cpp), which the grader finds beside itself.
add_executable(grader_runner runner.cpp)
target_link_libraries(grader_runner PRIVATE grader_cli)

add_executable(grader main.cpp)
target_link_libraries(grader PRIVATE grader_cli grader_evaluation CLI11::CLI11)
# The grader links drivers against the framework's archive; build it first.
add_dependencies(grader kit_course kit_exact kit_scene grader_runner)
