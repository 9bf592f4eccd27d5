# Benchmarks (Google Benchmark); `make bench` runs quartic-bench.
add_executable(quartic-bench
  bench_series.cpp
  bench_rk4.cpp
  bench_rigid_body.cpp
)
target_link_libraries(quartic-bench PRIVATE quartic_core benchmark::benchmark_main)
