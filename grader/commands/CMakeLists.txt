# grader_commands: what each of build/bin/grader's commands does (cli/ parses and calls them).
add_library(grader_commands STATIC
  batch.cpp
  bench.cpp
  selftest.cpp)
target_link_libraries(grader_commands PUBLIC grader_kit grader_grading)
