# Scene files (label "scene"): the loader on the bundled scenes and on broken ones, the procedural
# and OBJ meshes, and the apps' --scene drawing the course scenes exactly as the apps do without it.
add_executable(scene_tests scene_loader_tests.cpp scene_error_tests.cpp procedural_mesh_tests.cpp obj_mesh_tests.cpp)
target_link_libraries(scene_tests PRIVATE kit_scene kit_catch_main)
target_compile_definitions(scene_tests PRIVATE KIT_SCENES_DIR="${KIT_ROOT}/scenes")
kit_catch_tests(scene_tests PREFIX "scene/" LABELS scene)

# apps.<app>.scene_file_draws_the_course_scene: <app> --scene FILE writes the same PNG as <app>.
set(same_png ${CMAKE_CURRENT_SOURCE_DIR}/same_png.sh)
foreach(pair "a1_reference;a1_triangle" "a2_reference;a2_two_triangles")
  list(GET pair 0 app)
  list(GET pair 1 file)
  if(TARGET ${app})
    add_test(NAME scene.${app}.scene_file_draws_the_course_scene
             COMMAND bash ${same_png} $<TARGET_FILE:${app}> ${KIT_ROOT}/scenes/${file}.json)
    set_tests_properties(scene.${app}.scene_file_draws_the_course_scene PROPERTIES LABELS "scene;apps")
  endif()
endforeach()

# A broken scene file ends the app with an error naming the file and the field.
if(TARGET a2_reference)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/msaa_3.json "{\"objects\": [], \"effects\": {\"msaa\": 3}}\n")
  add_test(NAME scene.a2_reference.broken_scene_file_is_an_error
           COMMAND bash ${KIT_ROOT}/tests/apps/expect_run.sh --set RST_HEADLESS=1 --fails
                   --stderr "msaa_3\\.json: effects\\.msaa: expected one of 1, 2, 4, 8, 16" --
                   $<TARGET_FILE:a2_reference> --scene ${CMAKE_CURRENT_BINARY_DIR}/msaa_3.json out.png)
  set_tests_properties(scene.a2_reference.broken_scene_file_is_an_error PROPERTIES LABELS "scene;apps")
endif()
