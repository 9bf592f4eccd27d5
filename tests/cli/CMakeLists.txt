# SPDX-License-Identifier: BSD-3-Clause
# tests for src/cli: drive the built quartic-report binary and check its exit status,
# stdout and stderr.
add_executable(cli_tests
  run_binary.cpp
  output_reader.cpp
  test_help.cpp
  test_bad_input.cpp
  test_params.cpp
  test_solve.cpp
  test_spacecraft.cpp
  test_run.cpp
  test_hardening.cpp
  test_budget.cpp
  test_layout.cpp
  test_outputs.cpp
  test_formats.cpp
  test_page.cpp
  test_recipe.cpp
  test_environment.cpp
  test_extremes.cpp
  test_recipe_hostile.cpp
)
target_link_libraries(cli_tests PRIVATE quartic_test_support catch_main Catch2::Catch2 yaml-cpp Boost::headers ZLIB::ZLIB)
target_compile_definitions(cli_tests PRIVATE QUARTIC_REPORT_BIN="$<TARGET_FILE:quartic-report>"
  QUARTIC_FIGURES="${PROJECT_SOURCE_DIR}/figures"
  QUARTIC_REPORT_TESTS="${PROJECT_SOURCE_DIR}/tests/report"
  QUARTIC_TEMPLATES="${PROJECT_SOURCE_DIR}/templates")
add_dependencies(cli_tests quartic-report)
quartic_discover_tests(cli_tests)
