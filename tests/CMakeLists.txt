# Catch2's main, compiled once and linked into every test executable.
add_library(catch_main OBJECT catch_main.cpp)
target_link_libraries(catch_main PUBLIC Catch2::Catch2 quartic::warnings)

set(QUARTIC_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(plot)
add_subdirectory(render3d)
add_subdirectory(video)
add_subdirectory(report)
add_subdirectory(cli)
