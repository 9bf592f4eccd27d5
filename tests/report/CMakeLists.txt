# SPDX-License-Identifier: BSD-3-Clause
# The tests of a kind in its folder, kinds/KIND/test_KIND.cpp, are found, not listed.
file(GLOB QUARTIC_KIND_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kinds/*/test_*.cpp)
list(SORT QUARTIC_KIND_TESTS)

add_executable(report_tests
  ${QUARTIC_KIND_TESTS}
  test_json.cpp
  test_run.cpp
  test_yaml_tree.cpp
  test_map_reader.cpp
  test_experiment.cpp
  test_experiment_spacecraft.cpp
  test_style_file.cpp
  test_html.cpp
  test_rich_text.cpp
  test_metric.cpp
  test_parallel.cpp
  test_pipeline.cpp
  figures/test_view3d.cpp
  kinds/test_registry.cpp
)
# Kinds' tests include figures/figure_checks.hpp from here.
target_include_directories(report_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(report_tests PRIVATE quartic_report quartic_test_support catch_main Catch2::Catch2)
target_compile_definitions(report_tests PRIVATE QUARTIC_TEST_DATA="${QUARTIC_TEST_DATA}")
# The bad-input corpus (bad/), good experiments (good/) and the starter templates.
target_compile_definitions(report_tests PRIVATE
  QUARTIC_REPORT_TESTS="${CMAKE_CURRENT_SOURCE_DIR}"
  QUARTIC_TEMPLATES="${PROJECT_SOURCE_DIR}/templates")
quartic_discover_tests(report_tests)

# The HTML page in a real browser (headless Chromium through Selenium, Debian's python3,
# browser/test_page.py); skipped (77) where Chromium or Selenium is missing. Its screenshots
# at 1280 and 390 px go to screenshots/ here, to be looked at.
find_program(QUARTIC_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
# It runs every figure of figures/, 3D panels and MP4s among them (label 3d-mp4).
if(QUARTIC_DEBIAN_PYTHON3 AND TARGET quartic-report AND quartic_render3d_gl_BUILT
   AND quartic_video_mp4_BUILT)
  add_test(NAME "html: the page of a run in headless Chromium"
           COMMAND ${QUARTIC_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/browser/test_page.py
                   $<TARGET_FILE:quartic-report> ${PROJECT_SOURCE_DIR}/figures
                   ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
  set_tests_properties("html: the page of a run in headless Chromium" PROPERTIES
                       SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS 3d-mp4)
endif()
