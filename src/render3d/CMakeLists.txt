# The 3D layer, in two parts so that a 2D-only run never links libOSMesa:
#   quartic_render3d     scene description, meshes, camera and projection math, and the
#                        loader that dlopen()s the module on first render (no OpenGL);
#   quartic_render3d_gl  the OSMesa renderer, a MODULE exporting one C factory.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_library(quartic_render3d_gl MODULE
  gl/gl_functions.cpp
  gl/shaders.cpp
  gl/context.cpp
  gl/draw.cpp
  gl/module.cpp
)
quartic_layer(quartic_render3d_gl render3d)
# libOSMesa alone (it exports the GL entry points); never libGL.
target_link_libraries(quartic_render3d_gl PRIVATE PkgConfig::OSMESA)
# Not under QUARTIC_FUZZ: clang's sanitizer runtimes are linked into the executable
# only, and the module finds them there when loaded.
if(NOT QUARTIC_FUZZ)
  target_link_options(quartic_render3d_gl PRIVATE -Wl,--no-undefined)
endif()
set_target_properties(quartic_render3d_gl PROPERTIES
  PREFIX ""
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

add_library(quartic_render3d STATIC
  linalg.cpp
  transform.cpp
  mesh.cpp
  shapes.cpp
  tube.cpp
  camera.cpp
  scene.cpp
  image.cpp
  renderer.cpp
  detail/environment.cpp
  detail/frame.cpp
  detail/module_loader.cpp
)
add_library(quartic::render3d ALIAS quartic_render3d)
quartic_layer(quartic_render3d render3d)
target_link_libraries(quartic_render3d PRIVATE quartic::plugin)
set_target_properties(quartic_render3d PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The build tree's module is the loader's last resort for the build tree's programs (after
# the override and the installed place); building anything that links the loader builds it.
target_compile_definitions(quartic_render3d PRIVATE
  QUARTIC_RENDER3D_BUILD_MODULE="$<TARGET_FILE:quartic_render3d_gl>")
add_dependencies(quartic_render3d quartic_render3d_gl)

# Installed where the loader looks first after the override (src/plugin/loader.hpp).
install(TARGETS quartic_render3d_gl LIBRARY DESTINATION ${QUARTIC_INSTALL_MODULEDIR})
