# grader/evaluation
