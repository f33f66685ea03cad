kit_assignment(a1
  TASKS model_matrix.cpp projection_matrix.cpp rotation.cpp view_matrix.cpp
  APP main.cpp)
foreach(app a1 a1_reference)
  if(TARGET ${app})
    target_link_libraries(${app} PRIVATE kit_scene)  # --scene (docs/scenes.md)
  endif()
endforeach()
