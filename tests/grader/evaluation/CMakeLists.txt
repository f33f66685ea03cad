# tests/grader/evaluation
