# The student API: what task files, the apps and the handouts use.
add_library(kit_course STATIC triangle.cpp rasterizer.cpp shaded_draw.cpp clip.cpp line.cpp sample_pattern.cpp image_io.cpp
                              texture.cpp shader.cpp)
target_include_directories(kit_course PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kit_course PUBLIC Eigen3::Eigen ${OpenCV_LIBS} fmt::fmt)
target_include_directories(kit_course SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
