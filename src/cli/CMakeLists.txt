# The quartic-report command: a thin CLI11 layer over the report and core layers.
add_executable(quartic-report
  main.cpp
  arguments.cpp
  flags.cpp
  output.cpp
  params.cpp
  solve.cpp
  spacecraft.cpp
  experiments.cpp
)
set_target_properties(quartic-report PROPERTIES OUTPUT_NAME quartic-report)
target_include_directories(quartic-report PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quartic-report PRIVATE quartic_report CLI11::CLI11 fmt::fmt)
target_compile_definitions(quartic-report PRIVATE QUARTIC_REPORT_VERSION="${PROJECT_VERSION}")

include(GNUInstallDirs)
install(TARGETS quartic-report RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
