kit_assignment(a3
  TASKS rasterize_triangle.cpp phong_fragment_shader.cpp texture_fragment_shader.cpp bump_fragment_shader.cpp
        displacement_fragment_shader.cpp texture_bilinear.cpp
  UPSTREAM a2
  FILLS_TRIANGLES
  APP main.cpp)
