# perf/: one benchmark driver per stage plus the whole step; see perf/RESULTS.md.
