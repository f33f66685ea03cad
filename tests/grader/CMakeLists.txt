# Tests of the grader.
add_subdirectory(evaluation)
add_subdirectory(cli)
