# The per-assignment drivers (driver_io.h: `<a>_driver <input.json> <out-dir>`).
#
#   <a>_driver_objects    OBJECT library: the driver source alone. To link a variant, add the task
#                         objects (the student's for the tasks a test names, the reference's for
#                         every other task file of the assignment and of its upstream ones), and for
#                         an assignment that fills no triangles (a0, a1) framework/course/fill_not_linked.cpp;
#                         then link kit_scene (a "scene" input, scene_input.h; it brings
#                         kit_exact, kit_course, Eigen, OpenCV, fmt) and nlohmann_json.
#                         Compiling the driver source needs: C++17, the include folders
#                         assignments/<a> and its upstream ones (a2: assignments/a2, assignments/a1),
#                         framework/course/ and the engine folders of framework/, grader/drivers/;
#                         no compile definitions.
#   <a>_driver_reference  the driver with every task from reference/: it makes the expected outputs.
# A submission's drivers are linked by the grader itself (grader/toolchain/compile.h), not here.

# The assignments the build has (the Gradescope package has one and those upstream of it).
get_property(GRADER_ASSIGNMENTS GLOBAL PROPERTY KIT_ASSIGNMENTS)
foreach(assignment IN LISTS GRADER_ASSIGNMENTS)
  kit_include_dirs(${assignment} include_dirs)
  add_library(${assignment}_driver_objects OBJECT ${assignment}_driver.cpp)
  target_include_directories(${assignment}_driver_objects PUBLIC ${include_dirs} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${assignment}_driver_objects PUBLIC kit_scene nlohmann_json::nlohmann_json)

  add_executable(${assignment}_driver_reference $<TARGET_OBJECTS:${assignment}_driver_objects>)
  target_link_libraries(${assignment}_driver_reference PRIVATE ${assignment}_tasks_reference kit_scene
                                                               nlohmann_json::nlohmann_json)
endforeach()
