# Benchmarks of the batch area.
