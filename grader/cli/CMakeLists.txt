# build/bin/grader: parses the command line and calls the command (commands/).
add_executable(grader main.cpp)
target_link_libraries(grader PRIVATE grader_commands CLI11::CLI11)
# The grader links drivers against the framework's archive, runs tests with grader_runner beside
# it, and reads the engine's archives (what a task file must not call): build them first.
add_dependencies(grader kit_course kit_exact kit_scene kit_app grader_runner)
