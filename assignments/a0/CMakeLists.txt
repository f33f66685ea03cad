kit_assignment(a0
  TASKS warmup.cpp vectors.cpp point_in_triangle.cpp linear_2d.cpp affine_2d.cpp convolve_1d.cpp box_filter.cpp
  APP main.cpp)
