# Scene files (docs/students/scenes.md): the scene type, its loader, procedural and OBJ meshes, procedural
# textures, the effects a scene calls for, its warnings, and drawing it through the course API
# (for the assignment apps and the grader's drivers).
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyobjloader REQUIRED)
add_library(kit_scene STATIC scene.cpp scene_loader.cpp procedural_mesh.cpp obj_mesh.cpp mesh_triangles.cpp
                             scene_course_draw.cpp camera_matrices.cpp effect_set.cpp scene_warnings.cpp
                             procedural_texture.cpp)
target_include_directories(kit_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kit_scene PUBLIC kit_exact kit_course PRIVATE nlohmann_json::nlohmann_json
                                       tinyobjloader::tinyobjloader)
