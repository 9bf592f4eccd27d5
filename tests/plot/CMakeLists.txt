# SPDX-License-Identifier: BSD-3-Clause
# Shared demo figures (every artist type), used by the rasterizing tests and plot_demo.
add_library(plot_demo_figures STATIC demo_figure.cpp)
target_link_libraries(plot_demo_figures PUBLIC quartic_plot)

add_executable(plot_tests
  test_color.cpp
  test_style.cpp
  test_markup.cpp
  test_ticks.cpp
  test_range.cpp
  test_figure.cpp
  test_clip.cpp
  test_layout.cpp
  test_layout_check.cpp
  test_png.cpp
  test_render.cpp
  test_svg.cpp
  test_text_page.cpp
  test_raster.cpp
  test_image_source.cpp
  test_kept.cpp
)
# Cairo reads PNGs back (an independent decoder); yaml-cpp reads templates/paper-style.yaml.
target_link_libraries(plot_tests PRIVATE quartic_plot plot_demo_figures quartic_test_support catch_main Catch2::Catch2
  PkgConfig::CAIRO PkgConfig::PANGOCAIRO yaml-cpp)
target_compile_definitions(plot_tests PRIVATE QUARTIC_TEST_DATA="${QUARTIC_TEST_DATA}"
  QUARTIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
quartic_discover_tests(plot_tests)

# Writes the demo figures for inspection: plot_demo DIR (not a test).
add_executable(plot_demo plot_demo.cpp)
target_link_libraries(plot_demo PRIVATE plot_demo_figures)
