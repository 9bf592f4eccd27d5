add_executable(report_tests
  test_json.cpp
)
target_link_libraries(report_tests PRIVATE quartic_report catch_main Catch2::Catch2)
target_compile_definitions(report_tests PRIVATE QUARTIC_TEST_DATA="${QUARTIC_TEST_DATA}")
catch_discover_tests(report_tests)
