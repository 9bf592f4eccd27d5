# SPDX-License-Identifier: BSD-3-Clause
# tests for src/api: what the command and the Python module share.
add_executable(api_tests test_equation.cpp test_solve.cpp)
target_link_libraries(api_tests PRIVATE quartic::api catch_main Catch2::Catch2)
quartic_discover_tests(api_tests)
