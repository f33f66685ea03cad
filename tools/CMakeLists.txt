# Command-line tools on the scene pipeline (docs/students/effects.md); the benchmarks are in bench/.
add_executable(render_scene render_scene.cpp)
target_link_libraries(render_scene PRIVATE kit_effects)
