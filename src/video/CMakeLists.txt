# Video output, in two parts so that a program that never writes an MP4 never links libav*
# (linking them costs ~70 ms of start-up and 17 MB, docs/design.md §4):
#   quartic_video      the Mp4Encoder API and the loader that dlopen()s the module on the
#                      first encoder (no libav*);
#   quartic_video_mp4  libx264 through libavcodec into an MP4 from libavformat, a MODULE
#                      exporting one C factory.
# Headers as "video/...": through the project's quartic_layer() where it exists.
macro(quartic_video_layer target)
  if(COMMAND quartic_layer)
    quartic_layer(${target} video)
  else()
    target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  endif()
endmacro()

pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)

add_library(quartic_video_mp4 MODULE
  ffmpeg/yuv.cpp
  ffmpeg/sei.cpp
  ffmpeg/av_log.cpp
  ffmpeg/mp4_writer.cpp
  ffmpeg/module.cpp
)
quartic_video_layer(quartic_video_mp4)
target_link_libraries(quartic_video_mp4 PRIVATE PkgConfig::LIBAV)
# Not under QUARTIC_FUZZ: clang's sanitizer runtimes are linked into the executable
# only, and the module finds them there when loaded.
if(NOT QUARTIC_FUZZ)
  target_link_options(quartic_video_mp4 PRIVATE -Wl,--no-undefined)
endif()
set_target_properties(quartic_video_mp4 PROPERTIES
  PREFIX ""
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

add_library(quartic_video STATIC
  mp4.cpp
  detail/module_loader.cpp
  detail/faststart.cpp
)
add_library(quartic::video ALIAS quartic_video)
quartic_video_layer(quartic_video)
target_link_libraries(quartic_video PRIVATE quartic::plugin)
set_target_properties(quartic_video PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The build tree's module is the loader's last resort for the build tree's programs (after
# the override and the installed place); building anything that links the loader builds it.
target_compile_definitions(quartic_video PRIVATE
  QUARTIC_VIDEO_BUILD_MODULE="$<TARGET_FILE:quartic_video_mp4>")
add_dependencies(quartic_video quartic_video_mp4)

# Installed where the loader looks first after the override (src/plugin/loader.hpp).
install(TARGETS quartic_video_mp4 LIBRARY DESTINATION ${QUARTIC_INSTALL_MODULEDIR})
