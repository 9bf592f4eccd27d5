# Loading optional modules with dlopen on first use (render3d's GL, video's MP4).
add_library(quartic_plugin STATIC loader.cpp)
add_library(quartic::plugin ALIAS quartic_plugin)
quartic_layer(quartic_plugin plugin)
target_link_libraries(quartic_plugin PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(quartic_plugin PROPERTIES POSITION_INDEPENDENT_CODE ON)
