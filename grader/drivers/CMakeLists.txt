# grader/drivers
