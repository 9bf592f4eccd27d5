# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks (Google Benchmark); `make bench` runs quartic-bench and quartic-bench-run.
add_executable(quartic-bench
  bench_series.cpp
  bench_rk4.cpp
  bench_rigid_body.cpp
  bench_figures.cpp
  bench_attitude.cpp
  bench_html.cpp
)
target_link_libraries(quartic-bench PRIVATE quartic::core quartic::report quartic::warnings benchmark::benchmark_main)
target_compile_definitions(quartic-bench PRIVATE QUARTIC_FIGURES="${PROJECT_SOURCE_DIR}/figures")

# The command as users run it, in a process of its own: a parent of a few MB, so that the
# child's peak memory (wait4, which also counts the parent's peak at the spawn) is the
# command's own.
add_executable(quartic-bench-run bench_run.cpp)
target_link_libraries(quartic-bench-run PRIVATE benchmark::benchmark_main)
target_compile_definitions(quartic-bench-run PRIVATE QUARTIC_FIGURES="${PROJECT_SOURCE_DIR}/figures"
                                                    QUARTIC_CLI="$<TARGET_FILE:quartic-report>")
add_dependencies(quartic-bench-run quartic-report)

# Animation writers (bench_animation.cpp): GIF from the plot layer, MP4 through the loader
# (the module is loaded on the first MP4, as in the command).
target_sources(quartic-bench PRIVATE bench_animation.cpp)
target_link_libraries(quartic-bench PRIVATE quartic_plot quartic_video)
