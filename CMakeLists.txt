cmake_minimum_required(VERSION 3.18)
project(rasterization_course_kit LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# ccache, where installed (setup.sh installs it): a rebuild after a fresh clone, in any folder,
# takes seconds. Paths below the kit are hashed relative to it (CCACHE_BASEDIR) and the working
# folder is not hashed (CCACHE_NOHASHDIR), so that two clones share one cache.
find_program(KIT_CCACHE ccache)
if(KIT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER env CCACHE_BASEDIR=${CMAKE_CURRENT_SOURCE_DIR} CCACHE_NOHASHDIR=1 ${KIT_CCACHE})
endif()

option(KIT_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
if(KIT_SANITIZE)
  # -O1 -g1, as the sanitizers' docs advise: the same reports as -O0 -g with line numbers in them,
  # 20 % less compile time and tests that run several times faster (Eigen at -O0 is slow).
  add_compile_options(-O1 -g1)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# A program loads only the libraries it uses: OpenCV's highgui (and Qt with it) stays out of the
# drivers and tests that never open a window. An ASan driver linked with all of OpenCV's took
# 0.56 s to start (260 libraries), and the evaluation tests start one per test and mistake model.
add_link_options(-Wl,--as-needed)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs highgui)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Catch2 2 REQUIRED)

include(CTest)
include(Catch)
include(framework/kit.cmake)

add_subdirectory(framework)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools AND NOT KIT_SANITIZE)
  add_subdirectory(tools)
endif()
# The assignments that are here, in the course's order (an upstream one first): all of them in
# this repository and the student kit; in the Gradescope package, its own and those upstream of it.
file(GLOB assignment_lists CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/assignments
     ${CMAKE_CURRENT_SOURCE_DIR}/assignments/*/CMakeLists.txt)
list(SORT assignment_lists COMPARE NATURAL)
foreach(list_file IN LISTS assignment_lists)
  get_filename_component(assignment ${list_file} DIRECTORY)
  add_subdirectory(assignments/${assignment})
endforeach()
# kit_apps: every assignment's app and its reference, what setup.sh builds besides the grader.
get_property(kit_app_targets GLOBAL PROPERTY KIT_APPS)
add_custom_target(kit_apps)
if(kit_app_targets)
  add_dependencies(kit_apps ${kit_app_targets})
endif()
# The grader builds in the student kit too (grader export-kit, no reference/): there it runs only
# `grader selftest`, on the expected outputs shipped with the kit.
add_subdirectory(grader)
# The project's tests: the instructor's repository only (not the student kit, not the Gradescope
# package, which has reference/ but builds only the grader).
if(KIT_HAS_REFERENCE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  add_subdirectory(tests)
  # The benchmarks (commands, not tests), Release only: they measure with code in tests/.
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench AND NOT KIT_SANITIZE)
    add_subdirectory(bench)
  endif()
endif()
