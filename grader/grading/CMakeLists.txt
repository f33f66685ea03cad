# grader_grading: grading one submission (docs/instructors/grader.md, "Data flow"): intake, the reference
# side built once and cached, the student's compile, the link plan, the sandboxed runs and the
# trusted evaluation, into results (results/).
add_library(grader_grading STATIC
  course_build.cpp
  course_layout.cpp
  grade.cpp
  grading_context.cpp
  intake.cpp
  link_plan.cpp
  reference_cache.cpp
  sample_overlay.cpp
  student_build.cpp
  submission_output.cpp
  test_runs.cpp
  test_selection.cpp
  zip_archive.cpp)
target_link_libraries(grader_grading PUBLIC grader_toolchain grader_results grader_evaluation)
