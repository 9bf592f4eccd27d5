# Shared demo figures (every artist type), used by the rasterizing tests and plot_demo.
add_library(plot_demo_figures STATIC demo_figure.cpp)
target_link_libraries(plot_demo_figures PUBLIC quartic_plot)

add_executable(plot_tests
  test_ticks.cpp
)
target_link_libraries(plot_tests PRIVATE quartic_plot plot_demo_figures catch_main Catch2::Catch2)
target_compile_definitions(plot_tests PRIVATE QUARTIC_TEST_DATA="${QUARTIC_TEST_DATA}")
catch_discover_tests(plot_tests)

# Writes the demo figures for inspection: plot_demo DIR (not a test).
add_executable(plot_demo plot_demo.cpp)
target_link_libraries(plot_demo PRIVATE plot_demo_figures)
