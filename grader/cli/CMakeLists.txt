# grader/cli
