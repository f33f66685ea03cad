# tests/grader/cli
