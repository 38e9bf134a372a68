# Benchmarks: built with the project, run by tools/bench/run (not by the tests).
