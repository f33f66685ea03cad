# The scene pipeline compiled for each effect set (docs/students/effects.md), with its stages, shading and
# sampling helpers, mipmaps and counters; not linked by the apps, built for the tools and tests
# that use it (the student kit has neither).
add_library(kit_effects STATIC EXCLUDE_FROM_ALL effects_pipeline.cpp pipeline_counters_text.cpp mipmap.cpp)
target_include_directories(kit_effects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kit_effects PUBLIC kit_scene kit_exact)
