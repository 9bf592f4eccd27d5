# SPDX-License-Identifier: BSD-3-Clause
# Loading optional modules on first use (render3d's GL module, video's MP4 module): the one
# place that opens a shared object.
add_library(quartic_plugin STATIC loader.cpp)
add_library(quartic::plugin ALIAS quartic_plugin)
quartic_layer(quartic_plugin plugin)
target_link_libraries(quartic_plugin PRIVATE fmt::fmt ${CMAKE_DL_LIBS})
set_target_properties(quartic_plugin PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Where the installed modules are, relative to the installed executable (../lib/quartic-report
# with GNUInstallDirs' defaults), and the build tree, whose own modules only its programs use.
cmake_path(ABSOLUTE_PATH QUARTIC_INSTALL_MODULEDIR BASE_DIRECTORY ${CMAKE_INSTALL_PREFIX}
           OUTPUT_VARIABLE module_dir)
file(RELATIVE_PATH module_dir_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${module_dir})
file(REAL_PATH ${PROJECT_BINARY_DIR} build_tree)
target_compile_definitions(quartic_plugin PRIVATE
  QUARTIC_MODULE_DIR_FROM_BIN="${module_dir_from_bin}"
  QUARTIC_BUILD_TREE="${build_tree}")

# The modules' side of the boundary (boundary.hpp), header-only: a module links it, not the
# loader.
add_library(quartic_plugin_boundary INTERFACE)
add_library(quartic::plugin_boundary ALIAS quartic_plugin_boundary)
target_include_directories(quartic_plugin_boundary INTERFACE ${PROJECT_BINARY_DIR}/layers/plugin)
