# The window (OpenCV's highgui) and the assignment apps' shared code.
add_library(kit_app STATIC window.cpp app.cpp scene_app.cpp)
target_include_directories(kit_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kit_app PUBLIC kit_scene kit_course CLI11::CLI11)
