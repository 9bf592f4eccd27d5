# SPDX-License-Identifier: BSD-3-Clause
# Header-only helpers that any layer may use and that know nothing of the others.
add_library(quartic_util INTERFACE)
add_library(quartic::util ALIAS quartic_util)
set(util_root ${PROJECT_BINARY_DIR}/layers/util)
if(NOT EXISTS ${util_root}/util)
  file(MAKE_DIRECTORY ${util_root})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/util ${util_root}/util SYMBOLIC)
endif()
target_include_directories(quartic_util INTERFACE ${util_root})
