# Benchmarks (Google Benchmark); `make bench` runs quartic-bench.
add_executable(quartic-bench
  bench_series.cpp
  bench_rk4.cpp
  bench_rigid_body.cpp
  bench_figures.cpp
)
target_link_libraries(quartic-bench PRIVATE quartic_core quartic_report benchmark::benchmark_main)
target_compile_definitions(quartic-bench PRIVATE QUARTIC_FIGURES="${PROJECT_SOURCE_DIR}/figures")
