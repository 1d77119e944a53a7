# Benchmarks of the renders area.
