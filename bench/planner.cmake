# Benchmarks of the planner area.
