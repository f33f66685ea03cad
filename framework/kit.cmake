# Build helpers shared by every assignment.
#
# An assignment is a set of task files (one per task, the only files a student edits) plus an app
# (its public tests are grader test files). Every task file exists twice with the same name and
# declarations: the stub in assignments/<a>/ and the solution in reference/<a>/. Each program is
# built once per variant:
#   <a>             from the student's files
#   <a>_reference   from reference/<a>/, where it exists (the instructor's repository and the
#                   Gradescope package; not the student kit)
# Upstream assignments' task files come from the same variant, so A2's app draws with the
# student's own A1 projection, and A2's reference with A1's reference.

get_filename_component(KIT_ROOT "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
if(EXISTS "${KIT_ROOT}/reference")
  set(KIT_HAS_REFERENCE ON)
else()
  set(KIT_HAS_REFERENCE OFF)
endif()

# kit_task_sources(<assignment> <student|reference> <out-var>): the task files of the assignment
# and of everything upstream of it, from the given variant.
function(kit_task_sources assignment variant out)
  get_property(upstream GLOBAL PROPERTY KIT_${assignment}_UPSTREAM)
  get_property(tasks GLOBAL PROPERTY KIT_${assignment}_TASKS)
  set(result "")
  foreach(up IN LISTS upstream)
    kit_task_sources(${up} ${variant} up_sources)
    list(APPEND result ${up_sources})
  endforeach()
  if(variant STREQUAL "reference")
    set(dir "${KIT_ROOT}/reference/${assignment}")
  else()
    set(dir "${KIT_ROOT}/assignments/${assignment}")
  endif()
  foreach(task IN LISTS tasks)
    list(APPEND result "${dir}/${task}")
  endforeach()
  list(REMOVE_DUPLICATES result)
  set(${out} ${result} PARENT_SCOPE)
endfunction()

function(kit_include_dirs assignment out)
  get_property(upstream GLOBAL PROPERTY KIT_${assignment}_UPSTREAM)
  set(result "${KIT_ROOT}/assignments/${assignment}")
  foreach(up IN LISTS upstream)
    kit_include_dirs(${up} up_dirs)
    list(APPEND result ${up_dirs})
  endforeach()
  list(REMOVE_DUPLICATES result)
  set(${out} ${result} PARENT_SCOPE)
endfunction()

# kit_assignment(<name> TASKS <files...> [UPSTREAM <assignments...>] [APP <main.cpp>] [FILLS_TRIANGLES])
# The public tests are not programs of the build: they are the grader's test files marked
# "visible" (grader/tests/<name>/), run with `build/bin/grader selftest <name>`.
# FILLS_TRIANGLES: the assignment's tasks define rst::rasterizer::rasterize_triangle*; without it
# (and without an upstream that does) the app links framework/course/fill_not_linked.cpp instead.
# Task files compile against the student API alone: framework/course/, the assignment's headers,
# and the wall (framework/CMakeLists.txt) that names any other framework header as not part of it.
function(kit_assignment name)
  cmake_parse_arguments(ARG "FILLS_TRIANGLES" "APP" "TASKS;UPSTREAM" ${ARGN})
  get_property(known GLOBAL PROPERTY KIT_ASSIGNMENTS)
  foreach(up IN LISTS ARG_UPSTREAM)
    if(NOT up IN_LIST known)
      message(FATAL_ERROR "assignment ${name} builds on ${up}, which is not here (assignments/${up}/)")
    endif()
  endforeach()
  set_property(GLOBAL APPEND PROPERTY KIT_ASSIGNMENTS ${name})
  set_property(GLOBAL PROPERTY KIT_${name}_TASKS ${ARG_TASKS})
  set_property(GLOBAL PROPERTY KIT_${name}_UPSTREAM ${ARG_UPSTREAM})
  set(fills ${ARG_FILLS_TRIANGLES})
  foreach(up IN LISTS ARG_UPSTREAM)
    get_property(up_fills GLOBAL PROPERTY KIT_${up}_FILLS)
    if(up_fills)
      set(fills ON)
    endif()
  endforeach()
  set_property(GLOBAL PROPERTY KIT_${name}_FILLS ${fills})
  kit_include_dirs(${name} include_dirs)

  # The sanitizer build tests the reference's task code, not the stubs (it builds no app).
  set(variants student)
  if(KIT_SANITIZE)
    set(variants "")
  endif()
  if(EXISTS "${KIT_ROOT}/reference/${name}")
    list(APPEND variants reference)
  endif()
  foreach(variant IN LISTS variants)
    if(variant STREQUAL "reference")
      set(suffix _reference)
    else()
      set(suffix "")
    endif()
    kit_task_sources(${name} ${variant} sources)
    if(NOT fills)
      list(APPEND sources "${KIT_ROOT}/framework/course/fill_not_linked.cpp")
    endif()
    set(objects ${name}_tasks${suffix})
    add_library(${objects} OBJECT ${sources})
    target_include_directories(${objects} PUBLIC ${include_dirs} PRIVATE ${KIT_STUDENT_API_WALL})
    target_link_libraries(${objects} PUBLIC kit_course)

    # The sanitizer build (KIT_SANITIZE) tests the framework, the grader and the task code, not the
    # apps (tests/CMakeLists.txt).
    if(ARG_APP AND NOT KIT_SANITIZE)
      set_property(GLOBAL APPEND PROPERTY KIT_APPS ${name}${suffix})
      add_executable(${name}${suffix} ${ARG_APP})
      target_link_libraries(${name}${suffix} PRIVATE ${objects} kit_app)
    endif()
  endforeach()
endfunction()

# kit_grader_manifest(<file>): what the grader (grader/common/manifest.h) needs to know about the
# build, written at generate time: every assignment with its task files and their task ids (from
# the first "// A2T1: ..." line of each stub), its upstream assignments and include folders, and
# how to compile a student's task file and link a driver like the kit does (compiler, flags, the
# kit_course archive and the libraries it needs), which folders are the student API (with the
# wall after them), and which hold the engine headers that only trusted code (the drivers) sees. Call it after every kit_assignment().
function(kit_manifest_json_string value out)
  string(REPLACE "\\" "\\\\" value "${value}")
  string(REPLACE "\"" "\\\"" value "${value}")
  set(${out} "\"${value}\"" PARENT_SCOPE)
endfunction()

function(kit_manifest_json_list out)
  set(items "")
  foreach(item IN LISTS ARGN)
    kit_manifest_json_string("${item}" quoted)
    list(APPEND items "${quoted}")
  endforeach()
  list(JOIN items ", " joined)
  set(${out} "[${joined}]" PARENT_SCOPE)
endfunction()

function(kit_grader_manifest file)
  # Compiler flags as the kit's own targets get them (C++ standard, build type, directory options).
  string(TOUPPER "${CMAKE_BUILD_TYPE}" config)
  separate_arguments(flags UNIX_COMMAND "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${config}}")
  list(PREPEND flags "-std=c++${CMAKE_CXX_STANDARD}")
  get_directory_property(directory_options DIRECTORY "${KIT_ROOT}" COMPILE_OPTIONS)
  list(APPEND flags ${directory_options})
  get_directory_property(link_options DIRECTORY "${KIT_ROOT}" LINK_OPTIONS)

  # What a driver links after the kit_course archive: kit_scene (a test's scene input), kit_exact
  # (what kit_scene uses of it), kit_course again for what both use of it, then the libraries they
  # link: real library files (imported targets) and their include folders.
  set(libraries "$<TARGET_FILE:kit_scene>" "$<TARGET_FILE:kit_exact>" "$<TARGET_FILE:kit_course>")
  set(system_includes ${OpenCV_INCLUDE_DIRS})
  get_target_property(framework_links kit_course LINK_LIBRARIES)
  find_package(tinyobjloader REQUIRED)  # imported targets are per directory
  list(APPEND framework_links tinyobjloader::tinyobjloader)
  foreach(lib IN LISTS framework_links)
    if(TARGET ${lib})
      get_target_property(type ${lib} TYPE)
      if(NOT type STREQUAL "INTERFACE_LIBRARY")
        list(APPEND libraries "$<TARGET_LINKER_FILE:${lib}>")
      endif()
      get_target_property(lib_includes ${lib} INTERFACE_INCLUDE_DIRECTORIES)
      if(lib_includes)
        list(APPEND system_includes ${lib_includes})
      endif()
    else()
      list(APPEND libraries "${lib}")
    endif()
  endforeach()
  list(REMOVE_DUPLICATES system_includes)
  list(REMOVE_ITEM system_includes "/usr/include")

  kit_manifest_json_string("${KIT_ROOT}" root)
  kit_manifest_json_string("${CMAKE_BINARY_DIR}" build_dir)
  kit_manifest_json_string("${CMAKE_CXX_COMPILER}" compiler)
  kit_manifest_json_list(flags_json ${flags})
  kit_manifest_json_list(link_options_json ${link_options})
  kit_manifest_json_list(includes_json ${system_includes})
  kit_manifest_json_list(libraries_json ${libraries})
  kit_manifest_json_list(student_api_json "${KIT_ROOT}/framework/course" "${KIT_STUDENT_API_WALL}")
  kit_manifest_json_list(engine_json "${KIT_ROOT}/framework/exact" "${KIT_ROOT}/framework/scene"
                         "${KIT_ROOT}/framework/app" "${KIT_ROOT}/framework/pipeline")
  # The engine's libraries, folder by folder: what a task file must not call (the grader reads
  # their symbols, and probes their headers for inline functions: grader/toolchain/engine_calls.h).
  # The pipeline's folder is probed only, with no archive: its library (kit_effects, a minute to
  # compile, built for the tools and tests) is linked by no driver, so a call of its out-of-line
  # functions cannot link anyway.
  set(engine_libraries_json "[{\"folder\": \"framework/exact\", \"archive\": \"$<TARGET_FILE:kit_exact>\"},
    {\"folder\": \"framework/scene\", \"archive\": \"$<TARGET_FILE:kit_scene>\"},
    {\"folder\": \"framework/app\", \"archive\": \"$<TARGET_FILE:kit_app>\"},
    {\"folder\": \"framework/pipeline\", \"archive\": \"\"}]")
  if(KIT_SANITIZE)
    set(sanitize true)
  else()
    set(sanitize false)
  endif()
  if(KIT_HAS_REFERENCE)
    set(has_reference true)
  else()
    set(has_reference false)
  endif()

  get_property(assignments GLOBAL PROPERTY KIT_ASSIGNMENTS)
  set(assignment_entries "")
  foreach(a IN LISTS assignments)
    get_property(tasks GLOBAL PROPERTY KIT_${a}_TASKS)
    get_property(upstream GLOBAL PROPERTY KIT_${a}_UPSTREAM)
    get_property(fills GLOBAL PROPERTY KIT_${a}_FILLS)
    kit_include_dirs(${a} include_dirs)
    set(task_entries "")
    foreach(task IN LISTS tasks)
      set(stub "${KIT_ROOT}/assignments/${a}/${task}")
      set_property(DIRECTORY "${KIT_ROOT}" APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${stub}")
      file(STRINGS "${stub}" marker REGEX "^// A[0-9]+T[0-9]+[^:]*:" LIMIT_COUNT 1)
      if(NOT marker MATCHES "^// (A[0-9]+T[0-9]+)[^:]*: *(.*)$")
        message(FATAL_ERROR "${stub}: no task marker (a first line like \"// ${a}T1: what it is\")")
      endif()
      kit_manifest_json_string("${CMAKE_MATCH_1}" id)
      kit_manifest_json_string("${task}" task_file)
      kit_manifest_json_string("${CMAKE_MATCH_2}" title)
      list(APPEND task_entries "{\"id\": ${id}, \"file\": ${task_file}, \"title\": ${title}}")
    endforeach()
    list(JOIN task_entries ",\n        " task_json)
    kit_manifest_json_list(upstream_json ${upstream})
    kit_manifest_json_list(include_json ${include_dirs})
    if(fills)
      set(fills_json true)
    else()
      set(fills_json false)
    endif()
    list(APPEND assignment_entries "\"${a}\": {
      \"tasks\": [
        ${task_json}],
      \"upstream\": ${upstream_json},
      \"include_dirs\": ${include_json},
      \"fills_triangles\": ${fills_json}}")
  endforeach()
  list(JOIN assignment_entries ",\n    " assignments_json)

  file(GENERATE OUTPUT "${file}" CONTENT "{
  \"root\": ${root},
  \"build_dir\": ${build_dir},
  \"compiler\": ${compiler},
  \"compile_flags\": ${flags_json},
  \"link_options\": ${link_options_json},
  \"system_include_dirs\": ${includes_json},
  \"framework_archive\": \"$<TARGET_FILE:kit_course>\",
  \"libraries\": ${libraries_json},
  \"student_api_dirs\": ${student_api_json},
  \"engine_include_dirs\": ${engine_json},
  \"engine_libraries\": ${engine_libraries_json},
  \"sanitize\": ${sanitize},
  \"has_reference\": ${has_reference},
  \"assignments\": {
    ${assignments_json}}
}
")
endfunction()
