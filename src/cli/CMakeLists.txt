# SPDX-License-Identifier: BSD-3-Clause
# The quartic-report command: a thin CLI11 layer over the command layer (src/api).
add_executable(quartic-report
  main.cpp
  flags.cpp
  text.cpp
  output.cpp
  progress.cpp
  params.cpp
  solve.cpp
  spacecraft.cpp
  attitude.cpp
  experiments.cpp
)
set_target_properties(quartic-report PROPERTIES OUTPUT_NAME quartic-report)
quartic_layer(quartic-report cli)
target_link_libraries(quartic-report PRIVATE quartic::api quartic::io CLI11::CLI11 fmt::fmt)
# CLI11 is header-only and costs seconds of compile in each of its includers.
target_precompile_headers(quartic-report PRIVATE <CLI/CLI.hpp>)

install(TARGETS quartic-report RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
