# grader_results: what a grading produced (grading_result.h), scored without regard to any format
# (scoring.h), then written: results.json in Gradescope's or PrairieLearn's format, report.html,
# the gradebook and the table printed after a grading.
add_library(grader_results STATIC
  gradebook.cpp
  gradescope_results.cpp
  likeliest_mistake.cpp
  prairielearn_results.cpp
  report.cpp
  result_table.cpp
  results_file.cpp
  scoring.cpp)
target_link_libraries(grader_results PUBLIC grader_common grader_evaluation)
