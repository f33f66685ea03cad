kit_assignment(a1
  TASKS model_matrix.cpp projection_matrix.cpp rotation.cpp view_matrix.cpp
  APP main.cpp
  TESTS tests/test_model_matrix.cpp tests/test_projection_matrix.cpp tests/test_rotation.cpp
        tests/test_view_matrix.cpp)
