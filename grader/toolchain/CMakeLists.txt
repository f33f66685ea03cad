# grader_toolchain: compiling task files and linking drivers in the sandbox as the kit does,
# precompiled headers, and the symbol tables of objects.
add_library(grader_toolchain STATIC
  compile.cpp
  engine_calls.cpp
  precompiled_header.cpp
  symbols.cpp)
target_link_libraries(grader_toolchain PUBLIC grader_sandbox)
