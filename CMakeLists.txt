cmake_minimum_required(VERSION 3.18)
project(rasterization_course_kit LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(KIT_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
if(KIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs highgui)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Catch2 2 REQUIRED)

include(CTest)
include(Catch)
include(framework/kit.cmake)

add_subdirectory(framework)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools)
  add_subdirectory(tools)
endif()
foreach(assignment a0 a1 a2 a3)
  add_subdirectory(assignments/${assignment})
endforeach()
# The grader builds in the student kit too (grader export-kit, no reference/): there it runs only
# `grader selftest`, on the expected outputs shipped with the kit.
add_subdirectory(grader)
# The project's tests: the instructor's repository only (not the student kit, not the Gradescope
# package, which has reference/ but builds only the grader).
if(KIT_HAS_REFERENCE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  add_subdirectory(tests)
endif()
