# The exact core: coverage by snapped integer edge functions, exact area coverage.
add_library(kit_exact STATIC exact_raster.cpp coverage_area.cpp)
target_include_directories(kit_exact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kit_exact PUBLIC kit_course)
