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
  pendulum.cpp
  experiments.cpp
  completion.cpp
)
set_target_properties(quartic-report PROPERTIES OUTPUT_NAME quartic-report)
quartic_layer(quartic-report cli)
target_link_libraries(quartic-report PRIVATE quartic::api quartic::io CLI11::CLI11 fmt::fmt)
# CLI11 is header-only and costs seconds of compile in each of its includers.
target_precompile_headers(quartic-report PRIVATE <CLI/CLI.hpp>)

install(TARGETS quartic-report RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The bash and zsh completions, printed by the command from its own definitions
# (cli/completion.hpp) and installed where Debian's bash-completion and zsh look.
set(completions ${CMAKE_CURRENT_BINARY_DIR}/completions)
add_custom_command(
  OUTPUT ${completions}/quartic-report ${completions}/_quartic-report
  COMMAND ${CMAKE_COMMAND} -E make_directory ${completions}
  COMMAND quartic-report --completion bash > ${completions}/quartic-report
  COMMAND quartic-report --completion zsh > ${completions}/_quartic-report
  DEPENDS quartic-report)
add_custom_target(quartic-report-completions ALL
                  DEPENDS ${completions}/quartic-report ${completions}/_quartic-report)
install(FILES ${completions}/quartic-report
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
install(FILES ${completions}/_quartic-report
        DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions)
