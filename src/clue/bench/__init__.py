"""The benchmark: the fifteen tasks, their grader, and the tables of the paper."""
