# The framework, one library per folder (docs/instructors/architecture.md). Each folder includes only the
# folders below it:
#   course/    kit_course    the student API: Triangle, the rasterizer, shaders, textures, image I/O
#   exact/     kit_exact     the exact core: snapped coverage, exact areas            (uses course)
#   scene/     kit_scene     scene files, meshes, procedural textures, drawing a scene through the
#                            course API                                     (uses exact, course)
#   app/       kit_app       the window and the assignment apps               (uses scene, course)
#   pipeline/  kit_effects   the effects pipeline, for the tools and tests     (uses scene, exact)
# A student's task file sees only course/ (and its assignment's headers): kit_student_api_wall
# below makes every other framework header an #error naming itself.
add_subdirectory(course)
add_subdirectory(exact)
add_subdirectory(scene)
add_subdirectory(app)
add_subdirectory(pipeline)

add_library(kit_catch_main OBJECT catch_main.cpp)
target_link_libraries(kit_catch_main PUBLIC Catch2::Catch2)

# The wall around the student API: for every framework header outside course/, a header of the
# same name in build/student_api_wall/ that stops the compile with a message naming it. Task
# files get this folder after course/ on their include path, in the kit's build and in the
# grader's sandbox alike (its manifest names the folder: kit.cmake).
set(KIT_STUDENT_API_WALL "${CMAKE_BINARY_DIR}/student_api_wall" CACHE INTERNAL "")
file(GLOB engine_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exact/*.h ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.h
     ${CMAKE_CURRENT_SOURCE_DIR}/app/*.h ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/*.h)
file(REMOVE_RECURSE "${KIT_STUDENT_API_WALL}")
foreach(header IN LISTS engine_headers)
  get_filename_component(name "${header}" NAME)
  file(RELATIVE_PATH where "${KIT_ROOT}" "${header}")
  file(WRITE "${KIT_STUDENT_API_WALL}/${name}"
       "#error \"${name} is not part of the student API: it is ${where}, the kit's engine. A task file may "
       "include the headers of framework/course/ and its assignment's own (docs/students/README.md, 'What your code may "
       "use'); write this part yourself.\"\n")
endforeach()
