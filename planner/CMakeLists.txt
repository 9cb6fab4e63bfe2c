# planner: added with the optimizer
