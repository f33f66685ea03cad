kit_assignment(a2
  TASKS inside_triangle.cpp rasterize_triangle.cpp rasterize_triangle_msaa.cpp
  UPSTREAM a1
  FILLS_TRIANGLES
  APP main.cpp)
foreach(app a2 a2_reference)
  if(TARGET ${app})
    target_link_libraries(${app} PRIVATE kit_scene)  # --scene (docs/scenes.md)
  endif()
endforeach()
