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
  test_pendulum.cpp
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
  test_version.cpp
  test_conventions.cpp
)
target_link_libraries(cli_tests PRIVATE quartic_test_support catch_main Catch2::Catch2 yaml-cpp Boost::headers ZLIB::ZLIB)
target_compile_definitions(cli_tests PRIVATE QUARTIC_REPORT_BIN="$<TARGET_FILE:quartic-report>"
  QUARTIC_FIGURES="${PROJECT_SOURCE_DIR}/figures"
  QUARTIC_REPORT_TESTS="${PROJECT_SOURCE_DIR}/tests/report"
  QUARTIC_TEMPLATES="${PROJECT_SOURCE_DIR}/templates"
  QUARTIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" QUARTIC_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(cli_tests quartic-report)
quartic_discover_tests(cli_tests)

# The completion scripts the build generates (src/cli/CMakeLists.txt).
add_test(NAME "completion: bash and zsh complete every subcommand, flag and kind"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_completion.sh $<TARGET_FILE:quartic-report>
          ${PROJECT_BINARY_DIR}/src/cli/completions)
set_tests_properties("completion: bash and zsh complete every subcommand, flag and kind"
                     PROPERTIES LABELS cli)
