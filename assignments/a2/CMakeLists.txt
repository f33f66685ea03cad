kit_assignment(a2
  TASKS inside_triangle.cpp rasterize_triangle.cpp rasterize_triangle_msaa.cpp
  UPSTREAM a1
  FILLS_TRIANGLES
  APP main.cpp
  TESTS tests/test_inside_triangle.cpp tests/test_rasterize_triangle.cpp tests/test_rasterize_triangle_msaa.cpp)
