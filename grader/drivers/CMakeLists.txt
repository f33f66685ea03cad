# The per-assignment drivers (driver_io.h: `<a>_driver <input.json> <out-dir>`).
#
#   <a>_driver_objects    OBJECT library: the driver source alone. To link a variant, add the task
#                         objects (the student's for the tasks a test names, the reference's for
#                         every other task file of the assignment and of its upstream ones), and for
#                         an assignment that fills no triangles (a0, a1) framework/fill_not_linked.cpp;
#                         then link kit_scene (a "scene" input, scene_input.h), kit_framework
#                         (Eigen, OpenCV, fmt) and nlohmann_json.
#                         Compiling the driver source needs: C++17, the include folders
#                         assignments/<a> and its upstream ones (a2: assignments/a2, assignments/a1),
#                         framework/, grader/drivers/; no compile definitions.
#   <a>_driver_reference  the driver with every task from reference/: it makes the expected outputs.
#   <a>_driver_stubs      the driver with the untouched stubs (every test must fail with it).
#
# grader_driver_variant(<target> <assignment> <folder> [<task id>...]): a driver whose task files
# for the given task ids come from <folder> (when it has them) and every other one from
# reference/. Task id A<n>T<k> is the k-th file of the assignment's TASKS list (kit_assignment).

set(GRADER_VARIANT_DIR ${CMAKE_BINARY_DIR}/grader/variants CACHE INTERNAL "")
# The assignments the build has (the Gradescope package has one and those upstream of it).
get_property(GRADER_ASSIGNMENTS GLOBAL PROPERTY KIT_ASSIGNMENTS)

foreach(assignment IN LISTS GRADER_ASSIGNMENTS)
  kit_include_dirs(${assignment} include_dirs)
  add_library(${assignment}_driver_objects OBJECT ${assignment}_driver.cpp)
  target_include_directories(${assignment}_driver_objects PUBLIC ${include_dirs} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${assignment}_driver_objects PUBLIC kit_scene kit_framework nlohmann_json::nlohmann_json)

  add_executable(${assignment}_driver_reference $<TARGET_OBJECTS:${assignment}_driver_objects>)
  target_link_libraries(${assignment}_driver_reference PRIVATE ${assignment}_tasks_reference kit_scene kit_framework
                                                               nlohmann_json::nlohmann_json)
endforeach()

# One OBJECT library per task file and variant folder, so that variants share compiled files.
function(grader_task_object out assignment file)
  get_filename_component(stem "${file}" NAME_WE)
  string(MD5 hash "${file}")
  string(SUBSTRING "${hash}" 0 8 hash)
  set(target grader_obj_${assignment}_${stem}_${hash})
  if(NOT TARGET ${target})
    kit_include_dirs(${assignment} include_dirs)
    add_library(${target} OBJECT "${file}")
    target_include_directories(${target} PRIVATE ${include_dirs})
    target_link_libraries(${target} PRIVATE kit_framework)
  endif()
  set(${out} ${target} PARENT_SCOPE)
endfunction()

# The task files of <assignment> (and its upstream ones): from <folder> for the named task ids of
# <assignment>, from reference/ for the rest.
function(grader_variant_sources out assignment folder)
  set(tasks ${ARGN})
  get_property(upstream GLOBAL PROPERTY KIT_${assignment}_UPSTREAM)
  set(result "")
  foreach(up IN LISTS upstream)
    grader_variant_sources(up_sources ${up} "" "")
    list(APPEND result ${up_sources})
  endforeach()
  get_property(files GLOBAL PROPERTY KIT_${assignment}_TASKS)
  string(TOUPPER ${assignment} prefix)
  set(k 0)
  foreach(file IN LISTS files)
    math(EXPR k "${k} + 1")
    set(source "${KIT_ROOT}/reference/${assignment}/${file}")
    if("${prefix}T${k}" IN_LIST tasks AND EXISTS "${folder}/${file}")
      set(source "${folder}/${file}")
    endif()
    list(APPEND result "${source}")
  endforeach()
  list(REMOVE_DUPLICATES result)
  set(${out} ${result} PARENT_SCOPE)
endfunction()

function(grader_driver_variant target assignment folder)
  grader_variant_sources(sources ${assignment} "${folder}" ${ARGN})
  get_property(fills GLOBAL PROPERTY KIT_${assignment}_FILLS)
  if(NOT fills)
    list(APPEND sources "${KIT_ROOT}/framework/fill_not_linked.cpp")
  endif()
  set(objects "")
  foreach(source IN LISTS sources)
    # An upstream file is compiled with its own assignment's include folders (a subset).
    set(owner ${assignment})
    foreach(a IN LISTS GRADER_ASSIGNMENTS)
      if(source MATCHES "/${a}/[^/]+$")
        set(owner ${a})
      endif()
    endforeach()
    grader_task_object(object ${owner} "${source}")
    list(APPEND objects $<TARGET_OBJECTS:${object}>)
  endforeach()
  add_executable(${target} $<TARGET_OBJECTS:${assignment}_driver_objects> ${objects})
  target_link_libraries(${target} PRIVATE kit_scene kit_framework nlohmann_json::nlohmann_json)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${GRADER_VARIANT_DIR})
endfunction()

foreach(assignment IN LISTS GRADER_ASSIGNMENTS)
  string(TOUPPER ${assignment} prefix)
  get_property(files GLOBAL PROPERTY KIT_${assignment}_TASKS)
  list(LENGTH files n)
  set(all "")
  foreach(k RANGE 1 ${n})
    list(APPEND all ${prefix}T${k})
  endforeach()
  grader_driver_variant(${assignment}_driver_stubs ${assignment} "${KIT_ROOT}/assignments/${assignment}" ${all})
endforeach()
