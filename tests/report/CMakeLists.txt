add_executable(report_tests
  test_json.cpp
  test_yaml_tree.cpp
  test_map_reader.cpp
  test_experiment.cpp
  test_experiment_spacecraft.cpp
  test_style_file.cpp
  kinds/test_registry.cpp
  figures/test_archetypes.cpp
  figures/test_validation.cpp
  figures/test_separatrix.cpp
  figures/test_wick.cpp
  figures/test_wick_pairs.cpp
  figures/test_spacecraft.cpp
  figures/test_harmonic_map.cpp
  figures/test_flip_timing.cpp
  figures/test_attitude.cpp
  figures/test_polhodes.cpp
  figures/test_spectral_landscape.cpp
)
target_link_libraries(report_tests PRIVATE quartic_report quartic_test_support catch_main Catch2::Catch2)
target_compile_definitions(report_tests PRIVATE QUARTIC_TEST_DATA="${QUARTIC_TEST_DATA}")
# The bad-input corpus (bad/), good experiments (good/) and the starter templates.
target_compile_definitions(report_tests PRIVATE
  QUARTIC_REPORT_TESTS="${CMAKE_CURRENT_SOURCE_DIR}"
  QUARTIC_TEMPLATES="${PROJECT_SOURCE_DIR}/templates")
catch_discover_tests(report_tests)
