# grader_commands: what each of build/bin/grader's commands does (cli/ parses the command line and
# calls them): batch (resumable), selftest and bench (headers of their own), and the smaller ones
# (commands.h): list, rubric, grade, reference, export-kit, package; and the sandbox they all run
# student code in.
add_library(grader_commands STATIC
  batch.cpp
  bench.cpp
  grade_one.cpp
  kit_commands.cpp
  list.cpp
  rubric_handout.cpp
  sandbox_check.cpp
  selftest.cpp)
target_link_libraries(grader_commands PUBLIC grader_kit grader_grading)
