# grader_kit: the student kit (export-kit and its scan for what must not leak), the Gradescope
# autograder package (both take what contents.json lists, read at run time by kit_contents), and the
# rubric tables of the handouts.
add_library(grader_kit STATIC
  export_kit.cpp
  gradescope_package.cpp
  kit_contents.cpp
  kit_scan.cpp
  rubric.cpp)
target_link_libraries(grader_kit PUBLIC grader_grading)
