kit_assignment(a1
  TASKS model_matrix.cpp projection_matrix.cpp rotation.cpp view_matrix.cpp
  APP main.cpp)
