# SPDX-License-Identifier: BSD-3-Clause
# What every test executable shares: temporary directories, reading files back, the
# commands they run (a PDF's images through pdfimages), a relative module override.
add_library(quartic_test_support STATIC temp_dir.cpp relative_module.cpp)
target_include_directories(quartic_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
