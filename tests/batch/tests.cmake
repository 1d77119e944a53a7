# Tests of the batch area: generators, batches, statistics, collision rates.
