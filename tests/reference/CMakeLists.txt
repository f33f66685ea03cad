# The reference solutions' own tests (label "reference"): hand-computed values and the course's
# scenes. The test helpers live in tests/framework/support.
add_executable(reference_a1_tests a1_matrix_tests.cpp)
target_include_directories(reference_a1_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../framework)
target_link_libraries(reference_a1_tests PRIVATE a1_tasks_reference kit_scene kit_catch_main)
kit_catch_tests(reference_a1_tests PREFIX "reference/" LABELS reference)

add_executable(reference_a2_tests
  a2_scene_tests.cpp
  inside_triangle_tests.cpp
  msaa_tests.cpp)
target_include_directories(reference_a2_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../framework)
target_link_libraries(reference_a2_tests PRIVATE a2_tasks_reference kit_scene kit_catch_main)
kit_catch_tests(reference_a2_tests PREFIX "reference/" LABELS reference)

add_executable(reference_a3_tests a3_shading_tests.cpp)
target_link_libraries(reference_a3_tests PRIVATE a3_tasks_reference kit_scene kit_catch_main)
kit_catch_tests(reference_a3_tests PREFIX "reference/" LABELS reference)
