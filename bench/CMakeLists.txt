# Benchmarks (Google Benchmark); `make bench` runs quartic-bench.
