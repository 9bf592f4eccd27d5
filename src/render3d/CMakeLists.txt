# SPDX-License-Identifier: BSD-3-Clause
# The 3D layer, in two parts so that a 2D-only run never links libOSMesa:
#   quartic_render3d     scene description, meshes, camera and projection math, and the
#                        loader that opens the module on first render (no OpenGL);
#   quartic_render3d_gl  the OSMesa renderer, a MODULE exporting one C factory, built when
#                        QUARTIC_BUILD_3D is on and OSMesa is found: without it the program
#                        runs, and a 3D panel is refused at run time with what is missing.
if(QUARTIC_BUILD_3D)
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
endif()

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
  environment.cpp
  detail/frame.cpp
  detail/heap.cpp
)
add_library(quartic::render3d ALIAS quartic_render3d)
quartic_layer(quartic_render3d render3d)
target_link_libraries(quartic_render3d PRIVATE quartic::plugin)
set_target_properties(quartic_render3d PROPERTIES POSITION_INDEPENDENT_CODE ON)
quartic_module(quartic_render3d_gl LAYER render3d LOADER quartic_render3d OPTION QUARTIC_BUILD_3D
  FOUND "${OSMESA_FOUND}" MISSING "OSMesa (libosmesa6-dev)" MACRO_PREFIX QUARTIC_RENDER3D
  SOURCES gl/gl_functions.cpp gl/shaders.cpp gl/context.cpp gl/pool.cpp gl/draw.cpp gl/module.cpp
  # libOSMesa alone (it exports the GL entry points); never libGL.
  LINK PkgConfig::OSMESA)
set(quartic_render3d_gl_BUILT ${quartic_render3d_gl_BUILT} PARENT_SCOPE)
