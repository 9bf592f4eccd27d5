# The quartic-report command: a thin CLI11 layer over the report and core layers.

# The starter experiments, compiled in (each file as a raw string literal).
file(GLOB QUARTIC_STARTERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/starter-*.yaml)
list(SORT QUARTIC_STARTERS)
set(QUARTIC_STARTER_ENTRIES "")
foreach(starter IN LISTS QUARTIC_STARTERS)
  get_filename_component(name ${starter} NAME_WE)
  string(REPLACE "starter-" "" kind ${name})
  file(READ ${starter} text)
  string(APPEND QUARTIC_STARTER_ENTRIES "        {\"${kind}\", R\"starter(${text})starter\"},\n")
endforeach()
configure_file(starters.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/starters.cpp @ONLY)
add_executable(quartic-report
  main.cpp
  arguments.cpp
  flags.cpp
  output.cpp
  params.cpp
  solve.cpp
  spacecraft.cpp
  experiments.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/starters.cpp
)
set_target_properties(quartic-report PROPERTIES OUTPUT_NAME quartic-report)
target_include_directories(quartic-report PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quartic-report PRIVATE quartic_report CLI11::CLI11 fmt::fmt)
target_compile_definitions(quartic-report PRIVATE QUARTIC_REPORT_VERSION="${PROJECT_VERSION}")

include(GNUInstallDirs)
install(TARGETS quartic-report RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
