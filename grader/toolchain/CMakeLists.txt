# grader_toolchain: compiling task files and linking drivers in the sandbox as the kit does,
# precompiled headers, the symbol tables of objects, and functions extracted from an object alone.
add_library(grader_toolchain STATIC
  compile.cpp
  engine_calls.cpp
  extract_functions.cpp
  precompiled_header.cpp
  symbols.cpp)
target_link_libraries(grader_toolchain PUBLIC grader_sandbox)
