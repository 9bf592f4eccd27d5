# SPDX-License-Identifier: BSD-3-Clause
# tests for src/io: sets of files, staging directories, locks.
add_executable(io_tests test_output_directory.cpp)
target_link_libraries(io_tests PRIVATE quartic::io quartic_test_support catch_main Catch2::Catch2)
# A hang (two threads renaming at once) fails rather than blocks the suite.
quartic_discover_tests(io_tests PROPERTIES TIMEOUT 60)
