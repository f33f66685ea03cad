# grader_common: what every stage of the grader uses: files written atomically, temporary
# folders, content hashes, the job pool, points as text, and the build's manifest.

# What the grader needs to know about this build (framework/kit.cmake).
kit_grader_manifest("${CMAKE_BINARY_DIR}/grader/manifest.json")

add_library(grader_common STATIC
  atomic_file.cpp
  content_hash.cpp
  job_pool.cpp
  manifest.cpp
  temp_dir.cpp)
target_include_directories(grader_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(Threads REQUIRED)
target_link_libraries(grader_common PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
