kit_assignment(a2
  TASKS inside_triangle.cpp rasterize_triangle.cpp rasterize_triangle_msaa.cpp
  UPSTREAM a1
  FILLS_TRIANGLES
  APP main.cpp)
